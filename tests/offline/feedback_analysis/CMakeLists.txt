# The analyses of Theta on the rocket-car catalog: problem registry, benchmark, correction-space
# boundary search, theta scan.
find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
include(GoogleTest)
add_executable(gnc_feedback_analysis_tests analysis_test.cpp theta_scan_test.cpp)
target_link_libraries(gnc_feedback_analysis_tests PRIVATE gnc_feedback_analysis nlohmann_json::nlohmann_json
  GTest::gtest_main)
gtest_discover_tests(gnc_feedback_analysis_tests DISCOVERY_TIMEOUT 60)
