# benchmarks (Google Benchmark)
add_executable(bench_fclib bench_fclib.cpp)
target_link_libraries(bench_fclib PRIVATE benchmark::benchmark rubsim_contacts rubsim_flags rubsim_source_root)
target_compile_definitions(bench_fclib PRIVATE RUBSIM_FCLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/fclib")

# Time stepper on contact-rich models (uses the test model factories).
add_executable(bench_step bench_step.cpp ${PROJECT_SOURCE_DIR}/tests/support/models.cpp)
target_link_libraries(bench_step PRIVATE benchmark::benchmark rubsim_engine rubsim_flags rubsim_source_root)

# Rotor rubbing in a ring: shafts of 10, 100, 1000 elements, the 12 mm rig full and reduced.
add_executable(bench_rotor bench_rotor.cpp)
target_link_libraries(bench_rotor PRIVATE benchmark::benchmark rubsim_rotor rubsim_flags rubsim_source_root)

# Whole-run timings of the 12 mm rig scenarios, uncontrolled and controlled (issue 7 target 1).
add_executable(bench_rig bench_rig.cpp)
target_link_libraries(bench_rig PRIVATE rubsim_rotor rubsim_flags rubsim_source_root)

# Peer comparison with Siconos (issue 6 cross-check, issue 7 target 2): only when Siconos is found.
include(${PROJECT_SOURCE_DIR}/bench/siconos/siconos.cmake)
if(TARGET rubsim_siconos_peer)
  add_subdirectory(siconos)
endif()
