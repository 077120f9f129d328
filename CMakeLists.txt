# rubsim: a non-smooth multibody engine for rubbing rotors in active auxiliary bearings.
# One library target per folder; see docs/design (shared/design.md section 1) for the layering.
cmake_minimum_required(VERSION 3.18)
project(rubsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RUBSIM_WERROR "Treat warnings as errors (on in CI)" OFF)
option(RUBSIM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(RUBSIM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(RUBSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RUBSIM_NO_MALLOC_CHECK "Compile Eigen's runtime no-malloc check in (tests assert the step allocates nothing)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

# SuiteSparse 5 (Debian 12) ships no CMake config: locate CHOLMOD by hand.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
add_library(rubsim_suitesparse INTERFACE)
target_include_directories(rubsim_suitesparse SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(rubsim_suitesparse INTERFACE ${CHOLMOD_LIBRARY} ${UMFPACK_LIBRARY}
                      ${SUITESPARSECONFIG_LIBRARY})

add_library(rubsim_hdf5 INTERFACE)
target_include_directories(rubsim_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(rubsim_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
target_compile_definitions(rubsim_hdf5 INTERFACE ${HDF5_C_DEFINITIONS})

# Common warning and sanitizer flags for every rubsim target.
add_library(rubsim_flags INTERFACE)
target_compile_options(rubsim_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(RUBSIM_WERROR)
  target_compile_options(rubsim_flags INTERFACE -Werror)
endif()
if(RUBSIM_SANITIZE)
  target_compile_options(rubsim_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(rubsim_flags INTERFACE -fsanitize=address,undefined)
endif()

include_directories(${PROJECT_SOURCE_DIR})
if(RUBSIM_NO_MALLOC_CHECK)
  # One definition for every translation unit (Eigen's check is an inline function).
  add_compile_definitions(EIGEN_RUNTIME_NO_MALLOC)
endif()

add_subdirectory(contacts)
add_subdirectory(engine)
add_subdirectory(elements)
add_subdirectory(rotor)
add_subdirectory(controller)
add_subdirectory(app)
add_subdirectory(examples)

if(RUBSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RUBSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
