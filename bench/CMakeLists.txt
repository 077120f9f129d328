# benchmarks (Google Benchmark)
add_executable(bench_fclib bench_fclib.cpp)
target_link_libraries(bench_fclib PRIVATE benchmark::benchmark rubsim_contact_kernels rubsim_flags)
target_compile_definitions(bench_fclib PRIVATE RUBSIM_FCLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/fclib")
