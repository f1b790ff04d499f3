# gnc_recorder: topic selection, the MCAP sink and in-process tap, the DDS recorder against a
# DdsBus publisher (loopback, a leased domain); end to end through the gnc binary: `gnc record`
# ended by SIGINT, write errors reported at once, the 20-topic load test (gnc bench record), and
# `gnc launch --record` distributed and in process, read back with
# gnc::mcap::Reader and with the independent @mcap/core reader (fixture mcap_js of tests/runtime/mcap).
find_package(GTest REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
include(GoogleTest)

add_executable(gnc_recorder_tests topic_selection_test.cpp mcap_sink_test.cpp named_topics_test.cpp recorder_test.cpp
  topology_recording_test.cpp)
target_link_libraries(gnc_recorder_tests PRIVATE gnc_recorder gnc_mcap gnc_nodes GTest::gtest_main)
gtest_discover_tests(gnc_recorder_tests PROPERTIES TIMEOUT 120)

if(TARGET gnc)
  add_executable(gnc_recorder_cli_tests cli_util.cpp record_cli_test.cpp record_errors_test.cpp record_load_test.cpp
    launch_record_test.cpp record_crash_test.cpp record_liveliness_test.cpp)
  target_link_libraries(gnc_recorder_cli_tests PRIVATE gnc_recorder gnc_mcap gnc_dds GTest::gtest_main
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(gnc_recorder_cli_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GNC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" GNC_MCAP_JS_DIR="${CMAKE_BINARY_DIR}/tests/runtime/mcap/js")
  add_dependencies(gnc_recorder_cli_tests gnc gnc-environment gnc-navigation gnc-trajectory-update
                   gnc-drag-tracking)
  gtest_discover_tests(gnc_recorder_cli_tests PROPERTIES LABELS launch TIMEOUT 300 FIXTURES_REQUIRED mcap_js)
endif()
