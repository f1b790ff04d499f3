# The rocket-car study against the thesis (Section 5.4, Table 5.1) and `gnc example rocket-car`.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_rocket_car_tests rocket_car_test.cpp)
target_link_libraries(gnc_rocket_car_tests PRIVATE gnc_rocket_car gnc_ocp GTest::gtest_main)
gtest_discover_tests(gnc_rocket_car_tests)
if(TARGET gnc)
  add_test(NAME gnc_example_rocket_car_json COMMAND gnc example rocket-car --json --grid 21)
  set_tests_properties(gnc_example_rocket_car_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"switch_tau\": 0\\.6[0-9]+")
endif()
