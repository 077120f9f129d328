# The installed package (`cmake --install build --prefix P`):
#   P/include/rubsim/<folder>/*.h       the public headers, in the source tree's folder layout
#   P/lib/librubsim_*.a (or .so)         one library per layer
#   P/lib/cmake/rubsim/                  rubsimConfig.cmake, rubsimConfigVersion.cmake, targets
#   P/lib/pkgconfig/rubsim.pc            for non-CMake builds
#   P/bin/rubsim, P/share/rubsim/scripts the command line and the Python scripts it runs
# Imported targets: rubsim::base, contacts, controller, rotor_kernels, h5, engine, elements,
# rotor, scenario, and the umbrella rubsim::rubsim (all of them).
include(CMakePackageConfigHelpers)

add_library(rubsim_umbrella INTERFACE)
add_library(rubsim::rubsim ALIAS rubsim_umbrella)
set_target_properties(rubsim_umbrella PROPERTIES EXPORT_NAME rubsim)
get_property(rubsim_libraries GLOBAL PROPERTY RUBSIM_LIBRARIES)
target_link_libraries(rubsim_umbrella INTERFACE ${rubsim_libraries})
install(TARGETS rubsim_umbrella EXPORT rubsimTargets)

set(rubsim_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/rubsim)
install(EXPORT rubsimTargets NAMESPACE rubsim:: DESTINATION ${rubsim_cmake_dir} COMPONENT devel)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rubsimConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/rubsimConfig.cmake
                              INSTALL_DESTINATION ${rubsim_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/rubsimConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/rubsimConfig.cmake ${CMAKE_BINARY_DIR}/rubsimConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/rubsim_dependencies.cmake
        DESTINATION ${rubsim_cmake_dir} COMPONENT devel)

# pkg-config: the libraries from the top layer down, then their dependencies.
set(rubsim_pc_libs "")
list(REVERSE rubsim_libraries)
foreach(lib IN LISTS rubsim_libraries)
  get_target_property(type ${lib} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    string(APPEND rubsim_pc_libs " -l${lib}")
  endif()
endforeach()
set(rubsim_pc_deps "")
foreach(dep IN LISTS HDF5_C_LIBRARIES CHOLMOD_LIBRARY UMFPACK_LIBRARY SUITESPARSECONFIG_LIBRARY)
  string(APPEND rubsim_pc_deps " ${dep}")
endforeach()
set(rubsim_pc_cflags "")
if(RUBSIM_NO_MALLOC_CHECK)
  set(rubsim_pc_cflags " -DEIGEN_RUNTIME_NO_MALLOC")
endif()
foreach(dir IN LISTS HDF5_C_INCLUDE_DIRS CHOLMOD_INCLUDE_DIR)
  string(APPEND rubsim_pc_cflags " -I${dir}")
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/rubsim.pc.in ${CMAKE_BINARY_DIR}/rubsim.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/rubsim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
        COMPONENT devel)

# The scripts `rubsim plot` / `rubsim compare` run (app/script_commands.cpp looks in
# <bin>/../share/rubsim/scripts).
set(rubsim_scripts plot.py compare.py plot_campbell.py plot_regime_map.py measured.py signals.py
    render_frame.py)
list(TRANSFORM rubsim_scripts PREPEND ${PROJECT_SOURCE_DIR}/scripts/)
install(FILES ${rubsim_scripts} DESTINATION ${CMAKE_INSTALL_DATADIR}/rubsim/scripts
        COMPONENT runtime)
