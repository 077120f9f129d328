# rubsim: a non-smooth multibody engine for rubbing rotors in active auxiliary bearings.
# One library target per layer folder; the layer order is docs/decisions/0008-layers.md.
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
option(RUBSIM_BUILD_PYTHON "Build the Python package `rubsim` (python/) when pybind11 is found" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
include(GNUInstallDirs)

# rubsim::hdf5 and rubsim::suitesparse: the same imported targets in the build tree and in the
# installed package (cmake/rubsim_dependencies.cmake, included by rubsimConfig.cmake too).
include(cmake/rubsim_dependencies.cmake)

# Common warning and sanitizer flags for every rubsim target (build tree only).
add_library(rubsim_flags INTERFACE)
target_compile_options(rubsim_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(RUBSIM_WERROR)
  target_compile_options(rubsim_flags INTERFACE -Werror)
endif()
if(RUBSIM_SANITIZE)
  target_compile_options(rubsim_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(rubsim_flags INTERFACE -fsanitize=address,undefined)
endif()

# Shared libraries on request (-DBUILD_SHARED_LIBS=ON); installed programs find them through an
# RPATH relative to their own folder.
option(BUILD_SHARED_LIBS "Build the rubsim libraries as shared libraries" OFF)
file(RELATIVE_PATH rubsim_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${rubsim_bin_to_lib}")

# The version (project()) and, in a git checkout, the commit: base/version.h, `rubsim --version`
# and the attributes of every result file.
include(cmake/rubsim_version.cmake)

# The Python package (python/README.md): pybind11 (Debian: pybind11-dev) for Debian's python3,
# whose numpy, h5py and matplotlib it uses. Found before the libraries, which must then be
# position-independent (cmake/rubsim_targets.cmake).
set(RUBSIM_PYTHON OFF)
if(RUBSIM_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the rubsim package")
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    set(RUBSIM_PYTHON ON)
    message(STATUS "rubsim Python package: pybind11 ${pybind11_VERSION}, ${Python_EXECUTABLE}")
  else()
    message(STATUS "rubsim Python package: not built (pybind11 or the Python headers not found; "
                   "Debian: pybind11-dev python3-dev)")
  endif()
endif()

# One library per layer folder (docs/decisions/0008-layers.md); usage requirements on the
# targets, headers staged per target so that a layer sees only the layers below it.
include(cmake/rubsim_targets.cmake)

# The source root as include directory, for tests/ and bench/ only (they reach tests/support and
# every layer); the libraries and examples/ see the headers of the targets they link.
add_library(rubsim_source_root INTERFACE)
target_include_directories(rubsim_source_root INTERFACE ${PROJECT_SOURCE_DIR})

# In layer order (the pkg-config file lists the libraries in the reverse of this order).
add_subdirectory(base)
add_subdirectory(contacts)
add_subdirectory(controller)
add_subdirectory(engine)
add_subdirectory(elements)
add_subdirectory(rotor)
add_subdirectory(app)
add_subdirectory(examples)
if(RUBSIM_PYTHON)
  add_subdirectory(python)
endif()

# The installed package: rubsimConfig.cmake, rubsimConfigVersion.cmake, rubsimTargets.cmake
# (imported targets rubsim::engine, ... and the umbrella rubsim::rubsim) and rubsim.pc.
include(cmake/rubsim_install.cmake)

if(RUBSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RUBSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
