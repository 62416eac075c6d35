# Google Benchmark programs (not tests): run by hand, results in docs/performance.md.
add_executable(bench_stokes bench_stokes.cpp)
target_link_libraries(bench_stokes PRIVATE vekta_stokes benchmark::benchmark vekta_options)
target_include_directories(bench_stokes PRIVATE ${PROJECT_SOURCE_DIR}/tests)
