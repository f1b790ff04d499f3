# Replay of MCAP recordings (host only): loading a recording, republishing it over DDS (timed or
# in lockstep), driving one node with its recorded inputs and comparing its outputs
# (docs/recording.md).
find_package(yaml-cpp REQUIRED)
add_library(gnc_replay STATIC
  src/child_process.cpp
  src/comparison.cpp
  src/dds_harness.cpp
  src/drive.cpp
  src/in_process_harness.cpp
  src/message_fields.cpp
  src/publish.cpp
  src/record_load_test.cpp
  src/recording.cpp
  src/scenario_source.cpp
  src/stand_ins.cpp)
target_include_directories(gnc_replay PUBLIC include PRIVATE src)
target_link_libraries(gnc_replay PUBLIC gnc_msg gnc_bus gnc_dds gnc_mcap gnc_recorder gnc_nodes gnc_scenario gnc_catalog_cache
  gnc_launch PRIVATE yaml-cpp Threads::Threads)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_replay)
