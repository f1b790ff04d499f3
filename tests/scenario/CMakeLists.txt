# Tests of the scenario library (shipped scenarios, defaults, bad-input messages, paths, dump).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_scenario_tests
  test_bad_input_files.cpp
  test_bad_input_text.cpp
  test_defaults.cpp
  test_derived.cpp
  test_docs_example.cpp
  test_dump.cpp
  test_mutations.cpp
  test_paths.cpp
  test_scalar_text.cpp
  test_shipped_scenarios.cpp)
target_link_libraries(gnc_scenario_tests PRIVATE gnc_scenario GTest::gtest_main)
# The internal helpers (scalar text, suggestions) are tested through their headers.
target_include_directories(gnc_scenario_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../libs/scenario/src)
target_compile_definitions(gnc_scenario_tests PRIVATE
  GNC_SCENARIO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  GNC_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenarios"
  GNC_DOCS_SCENARIO_MD="${CMAKE_CURRENT_SOURCE_DIR}/../../docs/scenario.md")
gtest_discover_tests(gnc_scenario_tests)

find_package(benchmark REQUIRED)
add_executable(gnc_bench_scenario bench_scenario.cpp)
target_link_libraries(gnc_bench_scenario PRIVATE gnc_scenario benchmark::benchmark)
target_compile_definitions(gnc_bench_scenario PRIVATE GNC_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenarios")
