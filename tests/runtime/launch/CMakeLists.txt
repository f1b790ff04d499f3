# End-to-end launches of the gnc binary: distributed and in-process runs, faults, bad input
# stopped before any node starts.
find_package(GTest REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
include(GoogleTest)
add_executable(gnc_launch_test_intruder intruder_main.cpp)
target_link_libraries(gnc_launch_test_intruder PRIVATE gnc_dds)
add_executable(gnc_launch_tests bad_input_test.cpp launch_test.cpp)
# bad_input_test.cpp writes a catalog file (a rocket-car catalog with a NaN).
target_link_libraries(gnc_launch_tests PRIVATE gnc_dds gnc_feedback_analysis gnc_feedback_law GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(gnc_launch_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GNC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" GNC_INTRUDER="$<TARGET_FILE:gnc_launch_test_intruder>")
add_dependencies(gnc_launch_tests gnc_launch_test_intruder gnc gnc-environment gnc-navigation gnc-trajectory-update gnc-drag-tracking)
# A launch removes the shared memory earlier launches left (docs/topics.md): the test that checks
# what a killed launch leaves runs alone, or a concurrent launch's clean-up takes the files first.
set(shm_after_kill "Launch.SharedMemoryAKilledLaunchLeftIsRemovedByTheNextLaunch")
gtest_discover_tests(gnc_launch_tests TEST_FILTER "-${shm_after_kill}" PROPERTIES LABELS launch TIMEOUT 300)
gtest_discover_tests(gnc_launch_tests TEST_FILTER "${shm_after_kill}" PROPERTIES LABELS launch TIMEOUT 300 RUN_SERIAL TRUE)
