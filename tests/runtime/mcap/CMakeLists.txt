# gnc_mcap tests: C++ round trips, corruption, write errors, recovery, info text; the
# independent reader (@mcap/core under Node.js); the `gnc bag` command line.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(gnc_mcap_tests
  corruption_test.cpp crc32_test.cpp info_test.cpp memory_test.cpp metadata_test.cpp recover_test.cpp
  recover_checks_test.cpp round_trip_test.cpp write_errors_test.cpp)
target_link_libraries(gnc_mcap_tests PRIVATE gnc_mcap GTest::gtest_main)
gtest_discover_tests(gnc_mcap_tests)

# The independent reader: npm packages pinned by js/package-lock.json, installed once into the
# build tree by a CTest fixture.
set(js_dir ${CMAKE_CURRENT_BINARY_DIR}/js)
foreach(f package.json package-lock.json read_mcap.mjs write_mcap.mjs)
  configure_file(js/${f} ${js_dir}/${f} COPYONLY)
endforeach()
add_test(NAME mcap_js_setup COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/js/setup.sh ${js_dir})
set_tests_properties(mcap_js_setup PROPERTIES FIXTURES_SETUP mcap_js TIMEOUT 300)

add_executable(gnc_mcap_js_tests js_reader_test.cpp)
find_package(nlohmann_json REQUIRED)
target_link_libraries(gnc_mcap_js_tests PRIVATE gnc_mcap GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(gnc_mcap_js_tests PRIVATE GNC_MCAP_JS_DIR="${js_dir}")
gtest_discover_tests(gnc_mcap_js_tests PROPERTIES FIXTURES_REQUIRED mcap_js)

# The `gnc bag` subcommands (nodes/ is added before tests/, so the target exists by now).
if(TARGET gnc)
  add_executable(gnc_mcap_cli_tests cli_test.cpp)
  target_link_libraries(gnc_mcap_cli_tests PRIVATE gnc_mcap GTest::gtest_main)
  target_compile_definitions(gnc_mcap_cli_tests PRIVATE GNC_CLI="$<TARGET_FILE:gnc>")
  add_dependencies(gnc_mcap_cli_tests gnc)
  gtest_discover_tests(gnc_mcap_cli_tests)
endif()
