# RUBSIM_VERSION (from project()) and RUBSIM_GIT_COMMIT (the checkout's commit, "unknown" outside
# git), written to base/version.h in the build tree. The configure step reruns when the checkout's
# HEAD moves, so that the commit in result files is the one the program was built from.
find_package(Git QUIET)
set(RUBSIM_GIT_COMMIT "unknown")
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE rubsim_head OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE rubsim_git_rc ERROR_QUIET)
  if(rubsim_git_rc EQUAL 0)
    set(RUBSIM_GIT_COMMIT ${rubsim_head})
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --absolute-git-dir
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE rubsim_git_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(EXISTS ${rubsim_git_dir}/logs/HEAD)
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${rubsim_git_dir}/logs/HEAD)
    endif()
  endif()
endif()
configure_file(${PROJECT_SOURCE_DIR}/base/version.h.in
               ${CMAKE_BINARY_DIR}/generated/base/version.h @ONLY)
