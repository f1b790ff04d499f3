# Tests of libs/runtime/nodes: the node classes, the lockstep protocol, the run outputs.
find_package(GTest REQUIRED)
include(GoogleTest)
# Runs of the node classes (in process, and distributed through the gnc binary).
add_executable(gnc_nodes_tests arrival_order_test.cpp in_process_run_test.cpp predictor_corrector_run_test.cpp
  two_dof_run_test.cpp)
target_link_libraries(gnc_nodes_tests PRIVATE gnc_nodes gnc_launch gnc_catalog_cache GTest::gtest_main)
target_compile_definitions(gnc_nodes_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GNC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
# two_dof_run_test.cpp runs the gnc binary (distributed launch) and may prepare the catalog.
add_dependencies(gnc_nodes_tests gnc gnc-environment gnc-navigation gnc-trajectory-update gnc-drag-tracking)
gtest_discover_tests(gnc_nodes_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Unit tests of the parts that need no launcher.
add_executable(gnc_nodes_unit_tests shared_catalog_test.cpp reference_design_test.cpp sensitivity_reference_test.cpp
  topology_test.cpp update_stats_test.cpp)
target_link_libraries(gnc_nodes_unit_tests PRIVATE gnc_nodes gnc_entry_ocp gnc_feedback_analysis GTest::gtest_main)
target_compile_definitions(gnc_nodes_unit_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(gnc_nodes_unit_tests DISCOVERY_TIMEOUT 60)
target_include_directories(gnc_nodes_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
