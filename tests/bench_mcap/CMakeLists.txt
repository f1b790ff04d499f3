# Recorder throughput of gnc_mcap (samples/s, MB/s) for none, lz4 and zstd.
find_package(benchmark REQUIRED)
add_executable(gnc_bench_mcap bench_mcap.cpp)
target_link_libraries(gnc_bench_mcap PRIVATE gnc_mcap benchmark::benchmark)
