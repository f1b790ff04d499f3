# Google Benchmark executables (build/bin/gnc_bench_*): performance figures live here, never in
# unit tests. This folder is added last: some benchmarks link the test kits of tests/ folders.
find_package(benchmark REQUIRED)

add_executable(gnc_bench_models bench_models.cpp)
target_link_libraries(gnc_bench_models PRIVATE gnc_models benchmark::benchmark_main)
add_executable(gnc_bench_guidance bench_guidance.cpp ${PROJECT_SOURCE_DIR}/tests/flight/guidance/closed_loop.cpp)
target_include_directories(gnc_bench_guidance PRIVATE ${PROJECT_SOURCE_DIR}/tests/flight/guidance)
target_link_libraries(gnc_bench_guidance PRIVATE gnc_guidance gnc_random benchmark::benchmark_main)
add_executable(gnc_bench_feedback_law bench_feedback_law.cpp)
target_link_libraries(gnc_bench_feedback_law PRIVATE gnc_feedback_analysis benchmark::benchmark_main)
add_executable(gnc_bench_entry bench_entry.cpp)
target_link_libraries(gnc_bench_entry PRIVATE gnc_entry_ocp benchmark::benchmark_main)
# Rocket-car timings of the optimal-control engine: solve, sensitivity analysis and one
# Algorithm 1 update at 50, 100 and 200 grid points.
add_executable(gnc_bench_ocp bench_ocp.cpp)
target_link_libraries(gnc_bench_ocp PRIVATE gnc_rocket_car benchmark::benchmark)
add_executable(gnc_bench_scenario bench_scenario.cpp)
target_link_libraries(gnc_bench_scenario PRIVATE gnc_scenario benchmark::benchmark)
target_compile_definitions(gnc_bench_scenario PRIVATE GNC_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
# Round-trip latency between two processes over DdsBus (tests/runtime/dds test kit and peer).
add_executable(gnc_bench_dds bench_dds.cpp)
target_link_libraries(gnc_bench_dds PRIVATE gnc_dds_testkit benchmark::benchmark)
add_dependencies(gnc_bench_dds gnc_dds_test_peer)
# Recorder throughput of gnc_mcap (samples/s, MB/s) for none, lz4 and zstd.
add_executable(gnc_bench_mcap bench_mcap.cpp)
target_link_libraries(gnc_bench_mcap PRIVATE gnc_mcap benchmark::benchmark)
# The two guest-host links of the LEON2 guest (run by hand after the leon2_images test; needs
# the SPARC cross compiler, like tests/leon2).
if(TARGET gnc_leon2_link_testkit)
  add_executable(gnc_bench_leon2_link bench_leon2_link.cpp)
  target_link_libraries(gnc_bench_leon2_link PRIVATE gnc_leon2_link_testkit benchmark::benchmark_main)
endif()
