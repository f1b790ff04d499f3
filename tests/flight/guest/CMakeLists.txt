# The guest program's frame handling and online update (host build of libs/flight/guest).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_guest_tests guest_tracker_test.cpp guest_update_test.cpp)
target_link_libraries(gnc_guest_tests PRIVATE gnc_guest GTest::gtest_main)
gtest_discover_tests(gnc_guest_tests)
