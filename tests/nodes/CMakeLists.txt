find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB nodes_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(gnc_nodes_tests ${nodes_test_sources})
target_link_libraries(gnc_nodes_tests PRIVATE gnc_nodes_logic gnc_launch GTest::gtest_main)
target_compile_definitions(gnc_nodes_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GNC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
# two_dof_run_test.cpp runs the gnc binary (distributed launch) and may prepare the catalog.
add_dependencies(gnc_nodes_tests gnc gnc-environment gnc-navigation gnc-trajectory-update gnc-drag-tracking)
gtest_discover_tests(gnc_nodes_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Unit tests of the two-degree-of-freedom guidance parts that need no launcher (*_unit.cpp).
file(GLOB nodes_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_unit.cpp)
add_executable(gnc_nodes_unit_tests ${nodes_unit_sources})
target_link_libraries(gnc_nodes_unit_tests PRIVATE gnc_nodes_logic gnc_entry_ocp gnc_feedback_analysis GTest::gtest_main)
gtest_discover_tests(gnc_nodes_unit_tests DISCOVERY_TIMEOUT 60)
