# The catalog cache: its key, its folder, and `auto` resolved before the nodes start.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_catalog_cache_tests catalog_cache_test.cpp)
target_link_libraries(gnc_catalog_cache_tests PRIVATE gnc_catalog_cache gnc_scenario GTest::gtest_main)
gtest_discover_tests(gnc_catalog_cache_tests)
