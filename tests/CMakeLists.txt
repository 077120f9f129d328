# Catch2 2.13 tests, registered with CTest. tests/ mirrors the source tree.
find_package(Catch2 REQUIRED)
include(Catch)

add_library(rubsim_test_main OBJECT support/catch_main.cpp)
target_link_libraries(rubsim_test_main PUBLIC Catch2::Catch2 rubsim_source_root rubsim_base)

# rubsim_add_test(NAME SOURCES... LIBS libs...): one test executable, discovered by CTest.
function(rubsim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:rubsim_test_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 rubsim_flags rubsim_source_root ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    RUBSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RUBSIM_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    RUBSIM_FCLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/fclib")
  catch_discover_tests(${name} PROPERTIES TIMEOUT 600)
endfunction()

# Tiny real models shared by the tests (tests/support/models.h).
add_library(rubsim_test_support STATIC support/models.cpp)
target_link_libraries(rubsim_test_support PUBLIC rubsim_engine rubsim_source_root PRIVATE rubsim_flags)

# The process-wide allocation counter (tests/support/malloc_counter.h): one per executable.
add_library(rubsim_malloc_counter OBJECT support/malloc_counter.cpp)
target_link_libraries(rubsim_malloc_counter PRIVATE rubsim_flags rubsim_source_root rubsim_base)

add_subdirectory(contacts)
add_subdirectory(engine)
add_subdirectory(elements)
add_subdirectory(physics)
add_subdirectory(rotor)
add_subdirectory(controller)
add_subdirectory(app)
add_subdirectory(scripts)
if(RUBSIM_PYTHON)
  add_subdirectory(python)
endif()

# Peer cross-check with Siconos (optional: skipped with a message when Siconos is not found).
include(${PROJECT_SOURCE_DIR}/bench/siconos/siconos.cmake)
add_subdirectory(siconos)
