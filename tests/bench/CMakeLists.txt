# Google Benchmark executables (gnc_bench_*): performance figures live here, never in unit tests.
# Add one plain add_executable + target_link_libraries per benchmark below.
find_package(benchmark REQUIRED)

add_executable(gnc_bench_models bench_models.cpp)
target_link_libraries(gnc_bench_models PRIVATE gnc_models benchmark::benchmark_main)
add_executable(gnc_bench_feedback_law bench_feedback_law.cpp)
target_link_libraries(gnc_bench_feedback_law PRIVATE gnc_feedback_analysis benchmark::benchmark_main)
add_executable(gnc_bench_entry bench_entry.cpp)
target_link_libraries(gnc_bench_entry PRIVATE gnc_entry_ocp benchmark::benchmark_main)
