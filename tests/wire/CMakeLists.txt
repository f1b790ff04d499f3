find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_wire_tests crc32_test.cpp frame_test.cpp guest_messages_test.cpp guest_tracker_test.cpp
  update_messages_test.cpp guest_update_test.cpp)
target_link_libraries(gnc_wire_tests PRIVATE gnc_wire gnc_guidance_guest GTest::gtest_main)
gtest_discover_tests(gnc_wire_tests)
