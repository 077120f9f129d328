# Siconos peer programs (only when bench/siconos/siconos.cmake found Siconos).
# siconos_check: the agreement figures of the cross-check (docs/validation.md).
add_executable(siconos_check siconos_check.cpp)
target_link_libraries(siconos_check PRIVATE rubsim_siconos_peer rubsim_flags rubsim_source_root)
# bench_siconos: rubsim against Siconos per simulated second, side by side (docs/benchmarks.md).
add_executable(bench_siconos bench_siconos.cpp)
target_link_libraries(bench_siconos PRIVATE rubsim_siconos_peer rubsim_flags rubsim_source_root)
