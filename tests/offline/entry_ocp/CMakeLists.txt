# The entry problem on the host: grid refinement, the solved nominal and the catalog preparation.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_entry_ocp_tests grid_refinement_test.cpp)
target_link_libraries(gnc_entry_ocp_tests PRIVATE gnc_entry_ocp GTest::gtest_main)
gtest_discover_tests(gnc_entry_ocp_tests)
# The solved-nominal tests share one solve per process: one CTest test for the whole binary.
add_executable(gnc_entry_nominal_tests nominal_test.cpp preparation_test.cpp)
target_link_libraries(gnc_entry_nominal_tests PRIVATE gnc_entry gnc_entry_ocp GTest::gtest_main)
add_test(NAME gnc_entry_nominal_tests COMMAND gnc_entry_nominal_tests)
