# The messages' field lists (gnc/msg/fields.hpp) against idl/, the source of truth for DDS.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_msg_tests idl_fields_test.cpp)
target_link_libraries(gnc_msg_tests PRIVATE gnc_msg GTest::gtest_main)
target_compile_definitions(gnc_msg_tests PRIVATE GNC_IDL_DIR="${CMAKE_SOURCE_DIR}/idl")
gtest_discover_tests(gnc_msg_tests)
