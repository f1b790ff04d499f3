# The feedback law Theta and the catalog format, on the rocket-car catalog (rocket_car_fixture.hpp)
# and on a Mars-entry catalog.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_feedback_law_tests catalog_format_test.cpp catalog_errors_test.cpp nearest_reference_test.cpp
  theta_rocket_car_test.cpp)
target_link_libraries(gnc_feedback_law_tests PRIVATE gnc_feedback_law gnc_catalog_file gnc_feedback_analysis gnc_wire
  GTest::gtest_main)
gtest_discover_tests(gnc_feedback_law_tests DISCOVERY_TIMEOUT 60)

# Theta on a Mars-entry catalog: prepared once by the fixture test, then read by the tests.
add_executable(gnc_feedback_law_entry_tests entry_theta_test.cpp)
target_compile_definitions(gnc_feedback_law_entry_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(gnc_feedback_law_entry_tests PRIVATE gnc_feedback_law gnc_catalog_file gnc_entry_ocp
  gnc_nodes gnc_scenario GTest::gtest)
set(entry_catalog ${CMAKE_CURRENT_BINARY_DIR}/entry_test.gncs)
add_test(NAME FeedbackLawEntryCatalog COMMAND gnc_feedback_law_entry_tests --prepare ${entry_catalog})
set_tests_properties(FeedbackLawEntryCatalog PROPERTIES FIXTURES_SETUP feedback_law_entry TIMEOUT 600)
gtest_discover_tests(gnc_feedback_law_entry_tests DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED feedback_law_entry
  ENVIRONMENT GNC_FEEDBACK_ENTRY_CATALOG=${entry_catalog} TIMEOUT 600)
