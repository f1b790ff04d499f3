# Tests of the portable models library (and its host-only CSV loaders).
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB models_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(gnc_models_tests ${models_test_sources})
target_link_libraries(gnc_models_tests PRIVATE gnc_models gnc_models_io GTest::gtest_main)
gtest_discover_tests(gnc_models_tests)
