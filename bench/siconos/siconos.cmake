# Optional Siconos (Debian 12: libsiconos-kernel-dev 4.4, installed by scripts/setup when it can).
# Included by bench/CMakeLists.txt and tests/CMakeLists.txt; defines, only when Siconos is found:
#   rubsim_siconos       INTERFACE target: Siconos kernel + numerics headers (as system headers,
#                        so -Werror builds stay warning-free) and libraries
#   rubsim_siconos_peer  STATIC library: the peer models (C1)-(C4) in both engines (peer_cases.h)
# and sets RUBSIM_SICONOS_FOUND (ON/OFF) and RUBSIM_SICONOS_REASON (why not, for the skip test)
# as internal cache variables, so that every directory that includes this file sees them.
#
# Found by hand rather than through /usr/lib/cmake/siconos-*/siconos-config.cmake: Debian's config
# file names the io and control components and Boost targets whether or not their packages are
# installed, so find_package(siconos) fails on a machine with only the kernel packages.
# -DRUBSIM_SICONOS=OFF skips the search.
include_guard(GLOBAL)

option(RUBSIM_SICONOS "Build the Siconos peer cross-check and benchmark when Siconos is found" ON)

set(RUBSIM_SICONOS_FOUND OFF CACHE INTERNAL "")
set(RUBSIM_SICONOS_REASON "" CACHE INTERNAL "")
if(NOT RUBSIM_SICONOS)
  set(RUBSIM_SICONOS_REASON "disabled with -DRUBSIM_SICONOS=OFF" CACHE INTERNAL "")
  return()
endif()

find_path(SICONOS_KERNEL_INCLUDE_DIR SiconosKernel.hpp PATH_SUFFIXES siconos/kernel)
find_path(SICONOS_NUMERICS_INCLUDE_DIR SiconosNumerics.h PATH_SUFFIXES siconos/numerics)
find_path(SICONOS_CONFIG_INCLUDE_DIR SiconosConfig.h PATH_SUFFIXES siconos)
find_library(SICONOS_KERNEL_LIBRARY siconos_kernel)
find_library(SICONOS_NUMERICS_LIBRARY siconos_numerics)
find_package(Boost QUIET)
foreach(item "SICONOS_KERNEL_INCLUDE_DIR=header SiconosKernel.hpp"
             "SICONOS_NUMERICS_INCLUDE_DIR=header SiconosNumerics.h"
             "SICONOS_CONFIG_INCLUDE_DIR=header siconos/SiconosConfig.h"
             "SICONOS_KERNEL_LIBRARY=library libsiconos_kernel.so"
             "SICONOS_NUMERICS_LIBRARY=library libsiconos_numerics.so")
  string(REPLACE "=" ";" pair "${item}")
  list(GET pair 0 var)
  list(GET pair 1 what)
  if(NOT ${var})
    set(RUBSIM_SICONOS_REASON "no ${what}, from the Debian package libsiconos-kernel-dev"
        CACHE INTERNAL "")
    message(STATUS "Siconos: not found (${RUBSIM_SICONOS_REASON}): the peer cross-check is skipped")
    return()
  endif()
endforeach()
if(NOT Boost_FOUND)
  set(RUBSIM_SICONOS_REASON "Boost headers (libboost-dev, needed by the Siconos headers) not found"
      CACHE INTERNAL "")
  message(STATUS "Siconos: ${RUBSIM_SICONOS_REASON}: the peer cross-check is skipped")
  return()
endif()

# The package version (the CMake config file of Debian's 4.4.0 package says 4.5.0).
set(RUBSIM_SICONOS_VERSION "unknown")
find_program(DPKG_QUERY dpkg-query)
if(DPKG_QUERY)
  execute_process(COMMAND ${DPKG_QUERY} -W -f=\${Version} libsiconos-kernel-dev
                  OUTPUT_VARIABLE RUBSIM_SICONOS_VERSION ERROR_QUIET
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE dpkg_result)
  if(NOT dpkg_result EQUAL 0 OR RUBSIM_SICONOS_VERSION STREQUAL "")
    set(RUBSIM_SICONOS_VERSION "unknown")
  endif()
endif()
message(STATUS "Siconos: ${SICONOS_KERNEL_LIBRARY} (package ${RUBSIM_SICONOS_VERSION})")

add_library(rubsim_siconos INTERFACE)
target_include_directories(rubsim_siconos SYSTEM INTERFACE
  ${SICONOS_CONFIG_INCLUDE_DIR} ${SICONOS_KERNEL_INCLUDE_DIR} ${SICONOS_NUMERICS_INCLUDE_DIR}
  ${Boost_INCLUDE_DIRS})
target_link_libraries(rubsim_siconos INTERFACE ${SICONOS_KERNEL_LIBRARY}
                      ${SICONOS_NUMERICS_LIBRARY} ${CMAKE_DL_LIBS})

set(_peer ${PROJECT_SOURCE_DIR}/bench/siconos)
add_library(rubsim_siconos_peer STATIC
  ${_peer}/rubsim_side.cpp ${_peer}/siconos_side.cpp ${_peer}/compare.cpp)
target_link_libraries(rubsim_siconos_peer PUBLIC rubsim_source_root rubsim_rotor rubsim_rotor_kernels
                      PRIVATE rubsim_siconos rubsim_flags)
target_compile_definitions(rubsim_siconos_peer PRIVATE
                           RUBSIM_SICONOS_VERSION="${RUBSIM_SICONOS_VERSION}")
set(RUBSIM_SICONOS_FOUND ON CACHE INTERNAL "")
