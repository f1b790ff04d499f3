# Tests of libs/runtime/dds (loopback only, every test bounded in time); the test kit also
# serves tests/bench/bench_dds.cpp.
find_package(GTest REQUIRED)
include(GoogleTest)
find_program(IDLC idlc REQUIRED)  # Cyclone DDS's IDL compiler (cyclonedds-tools): idlc_test.cpp

add_library(gnc_dds_testkit STATIC samples.cpp exchange.cpp)
target_include_directories(gnc_dds_testkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gnc_dds_testkit PUBLIC gnc_dds)
target_compile_definitions(gnc_dds_testkit PRIVATE
  GNC_DDS_TEST_PEER="$<TARGET_FILE:gnc_dds_test_peer>")

add_executable(gnc_dds_test_peer peer_main.cpp)
target_link_libraries(gnc_dds_test_peer PRIVATE gnc_dds_testkit)

add_executable(gnc_dds_tests
  convert_test.cpp
  cdr_test.cpp
  config_test.cpp
  domain_lease_test.cpp
  idlc_test.cpp
  launch_identity_test.cpp
  bus_local_test.cpp
  bus_two_process_test.cpp
  shm_test.cpp)
target_link_libraries(gnc_dds_tests PRIVATE gnc_dds_testkit GTest::gtest_main)
target_compile_definitions(gnc_dds_tests PRIVATE GNC_IDL_DIR="${PROJECT_SOURCE_DIR}/idl" GNC_IDLC="${IDLC}")
add_dependencies(gnc_dds_tests gnc_dds_test_peer)
gtest_discover_tests(gnc_dds_tests PROPERTIES TIMEOUT 120 LABELS dds)
