# Monte Carlo campaign: statistics, dispersions, determinism, --case, shards/merge, dds, failures,
# resumable folders, run limits and worker crashes.
find_package(GTest REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
include(GoogleTest)
file(GLOB campaign_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(gnc_campaign_tests ${campaign_test_sources})
target_link_libraries(gnc_campaign_tests PRIVATE gnc_campaign GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(gnc_campaign_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GNC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(gnc_campaign_tests gnc gnc-environment gnc-navigation gnc-trajectory-update gnc-drag-tracking)
gtest_discover_tests(gnc_campaign_tests PROPERTIES LABELS campaign TIMEOUT 300 DISCOVERY_TIMEOUT 60)
# A real one-node Slurm cluster (scripts/slurm/local_cluster.sh): the campaign through
# scripts/slurm/mc_array.sh with one array task cancelled. Skipped (77) without root or packages.
add_test(NAME Campaign.SlurmClusterCancelledShard
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/gnc ${CMAKE_SOURCE_DIR})
set_tests_properties(Campaign.SlurmClusterCancelledShard PROPERTIES LABELS "campaign;slurm" TIMEOUT 600
  SKIP_RETURN_CODE 77)
