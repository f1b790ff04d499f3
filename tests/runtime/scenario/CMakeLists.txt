# Tests of the scenario library (shipped scenarios, defaults, bad-input messages, paths, dump).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_scenario_tests
  docs_keys_test.cpp
  bad_input_files_test.cpp
  bad_input_text_test.cpp
  defaults_test.cpp
  derived_test.cpp
  docs_example_test.cpp
  dump_test.cpp
  input_files_test.cpp
  mutations_test.cpp
  paths_test.cpp
  scalar_text_test.cpp
  shipped_scenarios_test.cpp)
target_link_libraries(gnc_scenario_tests PRIVATE gnc_scenario gnc_models_io gnc_input_file GTest::gtest_main)
# The internal helpers (scalar text, suggestions) are tested through their headers.
target_include_directories(gnc_scenario_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/runtime/scenario/src)
target_compile_definitions(gnc_scenario_tests PRIVATE
  GNC_SCENARIO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  GNC_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  GNC_DOCS_SCENARIO_MD="${PROJECT_SOURCE_DIR}/docs/scenario.md")
gtest_discover_tests(gnc_scenario_tests)
target_include_directories(gnc_scenario_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
