# The imported targets for the libraries that ship no usable CMake target on Debian 12, the same
# in the build tree (CMakeLists.txt) and for users of the installed package (rubsimConfig.cmake):
#   rubsim::hdf5         the HDF5 C library (after find_package(HDF5 COMPONENTS C))
#   rubsim::suitesparse  CHOLMOD, UMFPACK and SuiteSparse_config (SuiteSparse 5 has no config)
include_guard(GLOBAL)

if(NOT TARGET rubsim::hdf5)
  add_library(rubsim::hdf5 INTERFACE IMPORTED GLOBAL)
  set_target_properties(rubsim::hdf5 PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${HDF5_C_INCLUDE_DIRS};${HDF5_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${HDF5_C_LIBRARIES}"
    INTERFACE_COMPILE_DEFINITIONS "${HDF5_C_DEFINITIONS}")
endif()

if(NOT TARGET rubsim::suitesparse)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  find_library(UMFPACK_LIBRARY umfpack)
  find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
  foreach(v CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY UMFPACK_LIBRARY SUITESPARSECONFIG_LIBRARY)
    if(NOT ${v})
      message(FATAL_ERROR "rubsim: SuiteSparse not found (${v}); on Debian: apt-get install "
                          "libsuitesparse-dev")
    endif()
  endforeach()
  add_library(rubsim::suitesparse INTERFACE IMPORTED GLOBAL)
  set_target_properties(rubsim::suitesparse PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${CHOLMOD_LIBRARY};${UMFPACK_LIBRARY};${SUITESPARSECONFIG_LIBRARY}")
endif()
