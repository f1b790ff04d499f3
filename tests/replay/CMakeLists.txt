# gnc_replay: field comparison, scenario overrides, recordings read back, --drive in process
# (and over DDS), timed and lockstep replay over DDS, and the `gnc replay` command line.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(gnc_replay_tests replay_test_util.cpp test_comparison.cpp test_scenario_source.cpp test_drive.cpp)
target_link_libraries(gnc_replay_tests PRIVATE gnc_replay gnc_launch GTest::gtest_main)
target_compile_definitions(gnc_replay_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(gnc_replay_tests PROPERTIES TIMEOUT 300)
