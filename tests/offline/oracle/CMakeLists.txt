# The oracle: command inversion against the attitude loop, the problem's miss term, and the
# oracle on an undispersed and on dispersed campaign cases.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_oracle_tests command_test.cpp oracle_test.cpp)
target_link_libraries(gnc_oracle_tests PRIVATE gnc_oracle gnc_campaign gnc_launch GTest::gtest_main)
target_compile_definitions(gnc_oracle_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(gnc_oracle_tests PROPERTIES LABELS oracle TIMEOUT 600)
