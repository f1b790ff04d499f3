# Rocket-car timings of the optimal-control engine (Google Benchmark): solve, sensitivity
# analysis and one Algorithm 1 update at 50, 100 and 200 grid points.
find_package(benchmark REQUIRED)
add_executable(gnc_bench_ocp bench_ocp.cpp)
target_link_libraries(gnc_bench_ocp PRIVATE gnc_rocket_car benchmark::benchmark)
