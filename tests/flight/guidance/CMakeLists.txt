find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_guidance_tests
  attitude_loop_test.cpp
  bank_magnitude_test.cpp
  blend_gain_test.cpp
  closed_loop.cpp
  closed_loop_test.cpp
  drag_tracker_test.cpp
  drag_law_test.cpp
  error_dynamics_test.cpp
  lateral_logic_test.cpp
  miss_distance_test.cpp
  reference_profile_test.cpp
  tracking_gains_test.cpp)
target_link_libraries(gnc_guidance_tests PRIVATE gnc_guidance gnc_random GTest::gtest_main)
gtest_discover_tests(gnc_guidance_tests)
