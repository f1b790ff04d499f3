find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_entry_tests time_problem_test.cpp grid_refinement_test.cpp online_update_target_test.cpp
  energy_anchor_test.cpp)
target_link_libraries(gnc_entry_tests PRIVATE gnc_entry gnc_entry_ocp gnc_guidance_guest GTest::gtest_main)
gtest_discover_tests(gnc_entry_tests)
# The solved-nominal tests share one solve per process: one CTest test for the whole binary.
add_executable(gnc_entry_nominal_tests nominal_test.cpp preparation_test.cpp)
target_link_libraries(gnc_entry_nominal_tests PRIVATE gnc_entry gnc_entry_ocp GTest::gtest_main)
add_test(NAME gnc_entry_nominal_tests COMMAND gnc_entry_nominal_tests)
