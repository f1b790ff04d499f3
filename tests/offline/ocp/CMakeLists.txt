# The optimal-control engine: duals, transcription derivatives, scaling, the Ipopt adapter and the
# sensitivity analysis (on the rocket car), AD of the models, path constraints, entry rates.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_ocp_tests dual_test.cpp derivatives_test.cpp scaling_test.cpp ipopt_solver_test.cpp
               sensitivity_analysis_test.cpp models_ad_test.cpp path_constraint_test.cpp entry_rates_test.cpp)
target_link_libraries(gnc_ocp_tests PRIVATE gnc_ocp gnc_rocket_car gnc_entry GTest::gtest_main)
gtest_discover_tests(gnc_ocp_tests)
