# The catalog cache: its key, its folder, `auto` resolved and checked before the nodes start, a
# cached catalog that fails its check moved aside and prepared again (a small preparation).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_catalog_cache_tests catalog_cache_test.cpp)
target_link_libraries(gnc_catalog_cache_tests PRIVATE gnc_catalog_cache gnc_nodes gnc_entry_ocp gnc_catalog_file gnc_scenario
  GTest::gtest_main)
gtest_discover_tests(gnc_catalog_cache_tests)
