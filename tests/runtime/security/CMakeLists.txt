# DDS-Security (libs/runtime/security, docs/security.md): keystores checked with the openssl command
# line, secured DdsBus participants against intruder processes, and intrusions into secured
# launches (loopback only, each test bounded in time).
find_package(GTest REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
include(GoogleTest)

add_executable(gnc_security_intruder intruder_main.cpp)
target_link_libraries(gnc_security_intruder PRIVATE gnc_security nlohmann_json::nlohmann_json)

add_library(gnc_security_testkit STATIC intruder.cpp)
target_include_directories(gnc_security_testkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gnc_security_testkit PUBLIC nlohmann_json::nlohmann_json)
target_compile_definitions(gnc_security_testkit PRIVATE GNC_SECURITY_INTRUDER="$<TARGET_FILE:gnc_security_intruder>")

add_executable(gnc_security_tests keystore_test.cpp secure_bus_test.cpp)
target_link_libraries(gnc_security_tests PRIVATE gnc_security gnc_launch gnc_dds_testkit gnc_security_testkit
  GTest::gtest_main)
add_dependencies(gnc_security_tests gnc_security_intruder)
gtest_discover_tests(gnc_security_tests PROPERTIES TIMEOUT 120 LABELS security)

add_executable(gnc_security_launch_tests intrusion_test.cpp)
target_link_libraries(gnc_security_launch_tests PRIVATE gnc_dds_testkit gnc_security_testkit GTest::gtest_main)
target_compile_definitions(gnc_security_launch_tests PRIVATE GNC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(gnc_security_launch_tests gnc_security_intruder gnc gnc-environment gnc-navigation
  gnc-trajectory-update gnc-drag-tracking)
gtest_discover_tests(gnc_security_launch_tests PROPERTIES TIMEOUT 300 LABELS "security;launch")
