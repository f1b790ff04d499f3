find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_ocp_tests dual_test.cpp derivatives_test.cpp scaling_test.cpp ipopt_solver_test.cpp
               sensitivity_analysis_test.cpp rocket_car_test.cpp models_ad_test.cpp
               path_constraint_test.cpp entry_rates_test.cpp)
target_link_libraries(gnc_ocp_tests PRIVATE gnc_ocp gnc_rocket_car gnc_entry GTest::gtest_main)
gtest_discover_tests(gnc_ocp_tests)
if(TARGET gnc)
  add_test(NAME gnc_example_rocket_car_json COMMAND gnc example rocket-car --json --grid 21)
  set_tests_properties(gnc_example_rocket_car_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"switch_tau\": 0\\.6[0-9]+")
endif()
