# Tests of nodes/gnc, the command line: the one mapping of errors to exit codes, and the codes
# the verbs return through it.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_cli_tests exit_code_test.cpp)
target_include_directories(gnc_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/nodes/gnc)
target_link_libraries(gnc_cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(gnc_cli_tests PRIVATE GNC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(gnc_cli_tests gnc)
gtest_discover_tests(gnc_cli_tests)
