# Google Benchmark programs: they print figures and assert nothing. Run by hand:
#   ./build/release/tests/bench/bench_blas
add_executable(bench_blas blas_bench.cpp)
target_link_libraries(bench_blas PRIVATE gin_project_options torch benchmark::benchmark)
gin_use_pch(bench_blas)
