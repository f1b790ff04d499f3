# Recording of the project topics to MCAP (host only): the topic selection, the MCAP sink
# (schemas, channels, sequence numbers), the DDS recorder and the in-process bus tap
# (docs/recording.md).
add_library(gnc_recorder STATIC
  src/bus_tap.cpp
  src/mcap_sink.cpp
  src/named_topics.cpp
  src/raw_readers.cpp
  src/recorder.cpp
  src/topic_selection.cpp
  src/type_ops.cpp)
target_include_directories(gnc_recorder PUBLIC include PRIVATE src)
target_link_libraries(gnc_recorder PUBLIC gnc_bus gnc_msg gnc_dds gnc_mcap Threads::Threads)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_recorder)
