# rubsim_base (rubsim::base): the lowest layer, header only: num() for error messages
# (base/format.h), the version (base/version.h, generated) and the compile definitions every
# translation unit that includes a rubsim header must share.
rubsim_add_library(rubsim_base EXPORT base INTERFACE HEADERS base)
target_include_directories(rubsim_base INTERFACE $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)
install(FILES ${CMAKE_BINARY_DIR}/generated/base/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rubsim/base COMPONENT devel)
target_link_libraries(rubsim_base INTERFACE Eigen3::Eigen)
if(RUBSIM_NO_MALLOC_CHECK)
  # Eigen's check is an inline function: one definition for every translation unit, the users'
  # included (an INTERFACE definition, exported with the package).
  target_compile_definitions(rubsim_base INTERFACE EIGEN_RUNTIME_NO_MALLOC)
endif()
