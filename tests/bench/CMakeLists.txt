# Google Benchmark executables (gnc_bench_*): performance figures live here, never in unit tests.
# Add one plain add_executable + target_link_libraries per benchmark below.
find_package(benchmark REQUIRED)

add_executable(gnc_bench_models bench_models.cpp)
target_link_libraries(gnc_bench_models PRIVATE gnc_models benchmark::benchmark_main)
