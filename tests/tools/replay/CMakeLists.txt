# gnc_replay: field comparison, scenario overrides, recordings read back, --drive in process
# (and over DDS), timed and lockstep replay over DDS, and the `gnc replay` command line.
find_package(GTest REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
include(GoogleTest)

add_executable(gnc_replay_tests replay_test_util.cpp comparison_test.cpp scenario_source_test.cpp drive_test.cpp)
target_link_libraries(gnc_replay_tests PRIVATE gnc_replay gnc_launch GTest::gtest_main)
target_compile_definitions(gnc_replay_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(gnc_replay_tests PROPERTIES TIMEOUT 300)

if(TARGET gnc)
  add_executable(gnc_replay_cli_tests replay_test_util.cpp ${PROJECT_SOURCE_DIR}/tests/runtime/recorder/cli_util.cpp
    replay_cli_test.cpp)
  target_link_libraries(gnc_replay_cli_tests PRIVATE gnc_replay gnc_launch GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(gnc_replay_cli_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GNC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" GNC_MCAP_JS_DIR="${CMAKE_BINARY_DIR}/tests/runtime/mcap/js")
  add_dependencies(gnc_replay_cli_tests gnc gnc-environment gnc-navigation gnc-trajectory-update gnc-drag-tracking)
  gtest_discover_tests(gnc_replay_cli_tests PROPERTIES LABELS launch TIMEOUT 300)
endif()
