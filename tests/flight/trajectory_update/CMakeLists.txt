# The online update's terminal target and the energy re-anchoring of a partial step.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_trajectory_update_tests online_update_target_test.cpp energy_anchor_test.cpp)
target_link_libraries(gnc_trajectory_update_tests PRIVATE gnc_trajectory_update GTest::gtest_main)
gtest_discover_tests(gnc_trajectory_update_tests)
