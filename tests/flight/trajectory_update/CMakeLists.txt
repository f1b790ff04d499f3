# The on-board trajectory-update laws: the online update's terminal target, the energy
# re-anchoring of a partial step, the asynchronous update trigger and the verdict text.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_trajectory_update_tests online_update_target_test.cpp energy_anchor_test.cpp update_trigger_test.cpp
  update_verdict_test.cpp)
target_link_libraries(gnc_trajectory_update_tests PRIVATE gnc_trajectory_update GTest::gtest_main)
gtest_discover_tests(gnc_trajectory_update_tests)

# The predictor-corrector against its independent references: the truth simulation (CVODE, sim),
# a scan of the bank plane; configured from the scenarios (nodes::predictor_config), and the
# trajectory-update node's update slots.
add_executable(gnc_predictor_corrector_tests predictor_corrector_test.cpp)
target_link_libraries(gnc_predictor_corrector_tests PRIVATE gnc_trajectory_update gnc_nodes GTest::gtest_main)
target_compile_definitions(gnc_predictor_corrector_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(gnc_predictor_corrector_tests DISCOVERY_TIMEOUT 60)
