# The door of every input file: regular files only, the size limits.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_input_file_tests input_file_test.cpp)
target_link_libraries(gnc_input_file_tests PRIVATE gnc_input_file GTest::gtest_main)
gtest_discover_tests(gnc_input_file_tests PROPERTIES TIMEOUT 60)
target_include_directories(gnc_input_file_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
