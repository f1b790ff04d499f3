# Fast DDS transport (host only): IDL-generated topic types (idl/ at the repository root,
# generated at build time by fastddsgen, never committed), conversions to and from gnc::msg,
# the loopback-only participant set-up and its DDS-Security properties, the domain-id allocator, stale-SHM clean-up, CDR
# serialisation for recording and DdsBus (docs/topics.md).
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(OpenSSL REQUIRED)  # HMAC-SHA256 of the launch identity
find_program(FASTDDSGEN fastddsgen REQUIRED)
find_package(Java COMPONENTS Runtime REQUIRED)  # fastddsgen needs it but does not declare it

set(idl_dir ${PROJECT_SOURCE_DIR}/idl)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(gen_out ${gen_dir}/gnc/idl)
file(MAKE_DIRECTORY ${gen_out})
set(topics Tick TruthState ImuSample NavEstimate ReferenceTrajectory BankCommand NodeStatus RunResult)

set(gen_sources)
set(gen_outputs)
set(idl_files)
foreach(t ${topics})
  list(APPEND gen_outputs ${gen_out}/${t}.h ${gen_out}/${t}.cxx ${gen_out}/${t}PubSubTypes.h ${gen_out}/${t}PubSubTypes.cxx)
  list(APPEND gen_sources ${gen_out}/${t}.cxx ${gen_out}/${t}PubSubTypes.cxx)
  list(APPEND idl_files ${idl_dir}/${t}.idl)
endforeach()
# One fastddsgen run for all topics: two runs at once into the same folder (make -j2) can end
# without writing their last files, and the build then stops on a missing PubSubTypes.cxx.
add_custom_command(
  OUTPUT ${gen_outputs}
  COMMAND ${FASTDDSGEN} -replace -d ${gen_out} ${idl_files}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen idl/*.idl"
  VERBATIM)
# Generated code is not ours to fix: no warnings from it.
set_source_files_properties(${gen_sources} PROPERTIES COMPILE_OPTIONS "-w")

# The IDL text of every topic, embedded for recorders that store schemas (idl_text()).
string(REPLACE ";" "," topic_csv "${topics}")
add_custom_command(
  OUTPUT ${gen_dir}/idl_texts.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${gen_dir}/idl_texts.cpp -DTOPICS=${topic_csv} -DIDL_DIR=${idl_dir}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_idl.cmake
  DEPENDS ${idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_idl.cmake
  COMMENT "embedding idl/*.idl"
  VERBATIM)

add_library(gnc_dds STATIC
  ${gen_sources}
  ${gen_dir}/idl_texts.cpp
  src/convert.cpp
  src/dds_config.cpp
  src/dds_security.cpp
  src/security_events.cpp
  src/dds_bus.cpp
  src/domain_lease.cpp
  src/launch_identity.cpp
  src/participant.cpp
  src/shm_clean.cpp
  src/topic_qos.cpp
  src/topic_types.cpp)
# Every generated header exists before any source of gnc_dds compiles (the Makefile generator
# orders a source only after the outputs it is known to include, unknown on a first build).
add_custom_target(gnc_dds_idl DEPENDS ${gen_outputs})
add_dependencies(gnc_dds gnc_dds_idl)
target_include_directories(gnc_dds PUBLIC include ${gen_dir} PRIVATE src)
target_link_libraries(gnc_dds PUBLIC gnc_bus gnc_msg fastrtps fastcdr Threads::Threads PRIVATE OpenSSL::Crypto)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_dds)
