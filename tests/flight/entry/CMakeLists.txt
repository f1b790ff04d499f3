# The entry problem (Problem 6.15) against its time-domain and energy-domain forms.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_entry_tests time_problem_test.cpp constraints_without_quadrature_test.cpp)
target_link_libraries(gnc_entry_tests PRIVATE gnc_entry gnc_ocp gnc_models GTest::gtest_main)
gtest_discover_tests(gnc_entry_tests)
