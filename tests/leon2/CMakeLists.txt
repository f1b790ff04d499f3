# LEON2 (SPARC V8) tool chain, run-time and QEMU harness (scripts/leon2, docs/leon2.md).
# Host unit tests always run; the image tests need the SPARC cross compiler (and skip with the
# Debian package named when it or QEMU is missing). The newlib cache is shared between build
# trees (LEON2_NEWLIB_DIR, default build-leon2/newlib in the source tree; a lock serialises
# builds); the run-time and the test images go to this build tree.
find_package(GTest REQUIRED)
include(GoogleTest)

set(LEON2_SCRIPTS ${CMAKE_SOURCE_DIR}/scripts/leon2)
set(LEON2_NEWLIB_DIR ${CMAKE_SOURCE_DIR}/build-leon2/newlib CACHE PATH "newlib cache for the LEON2 tests")
set(LEON2_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(LEON2_ENV "LEON2_BUILD=${CMAKE_CURRENT_BINARY_DIR}/rt" "LEON2_NEWLIB=${LEON2_NEWLIB_DIR}")

# V8 helpers against the host's operators, the plugin's instruction classifier.
add_library(leon2_v8_helpers_host STATIC ${LEON2_SCRIPTS}/rt/v8_helpers.c)
target_compile_definitions(leon2_v8_helpers_host PRIVATE LEON2_HOST_TEST)
add_executable(gnc_leon2_host_tests v8_helpers_test.cpp classify_test.cpp)
target_include_directories(gnc_leon2_host_tests PRIVATE ${LEON2_SCRIPTS}/plugin)
target_link_libraries(gnc_leon2_host_tests PRIVATE leon2_v8_helpers_host GTest::gtest_main)
gtest_discover_tests(gnc_leon2_host_tests)

add_test(NAME leon2_cycle_model COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cycles_test.sh ${LEON2_WORK}/cycles)

# The flight libraries (libs/flight) compile with the LEON2 flight configuration (skips, naming the
# package, without the cross compiler or newlib-source).
add_test(NAME portable_sparc COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-portable.sh ${CMAKE_BINARY_DIR}/build-sparc)
set_tests_properties(portable_sparc PROPERTIES FIXTURES_REQUIRED leon2_newlib FIXTURES_SETUP leon2_portable
  TIMEOUT 600 SKIP_RETURN_CODE 77 ENVIRONMENT "${LEON2_ENV}")

find_program(LEON2_CROSS_CXX sparc64-linux-gnu-g++-12)
if(NOT LEON2_CROSS_CXX)
  add_test(NAME leon2_toolchain COMMAND sh -c
    "echo 'sparc64-linux-gnu-g++-12 not found: install the Debian packages g++-12-sparc64-linux-gnu lib32stdc++-12-dev-sparc64-cross libc6-dev-sparc-sparc64-cross newlib-source'; exit 77")
  set_tests_properties(leon2_toolchain PROPERTIES SKIP_RETURN_CODE 77)
  return()
endif()

add_test(NAME leon2_newlib COMMAND ${LEON2_SCRIPTS}/build-newlib.sh ${LEON2_NEWLIB_DIR})
set_tests_properties(leon2_newlib PROPERTIES FIXTURES_SETUP leon2_newlib TIMEOUT 900 SKIP_RETURN_CODE 2
  ENVIRONMENT "${LEON2_ENV}")

# (a) the images build and are pure V8 (build.sh checks the image and every input).
add_test(NAME leon2_images COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build-images.sh ${CMAKE_CURRENT_BINARY_DIR}/images)
set_tests_properties(leon2_images PROPERTIES FIXTURES_SETUP leon2_images FIXTURES_REQUIRED leon2_newlib
  TIMEOUT 300 ENVIRONMENT "${LEON2_ENV}")

add_test(NAME leon2_check_v8_rejects_v9 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_v8_rejects_v9.sh ${LEON2_WORK}/v9)
set_tests_properties(leon2_check_v8_rejects_v9 PROPERTIES FIXTURES_REQUIRED leon2_newlib ENVIRONMENT "${LEON2_ENV}")

# An image linked with the CMake-built flight libraries (the portable_sparc tree) runs.
add_test(NAME leon2_flight_image COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/flight_image.sh ${CMAKE_CURRENT_BINARY_DIR}/flight)
set_tests_properties(leon2_flight_image PROPERTIES FIXTURES_REQUIRED "leon2_newlib;leon2_portable" TIMEOUT 300
  SKIP_RETURN_CODE 77 ENVIRONMENT "${LEON2_ENV};LEON2_PORTABLE_BUILD=${CMAKE_BINARY_DIR}/build-sparc")

# The QEMU tests and the benchmark set LEON2_BUILD/LEON2_NEWLIB themselves (link_env.cpp; a
# list-valued ENVIRONMENT does not survive gtest_discover_tests).
set(LEON2_PATH_DEFS LEON2_IMAGE_DIR="${CMAKE_CURRENT_BINARY_DIR}/images" LEON2_SCRIPTS_DIR="${LEON2_SCRIPTS}"
  LEON2_RT_DIR="${CMAKE_CURRENT_BINARY_DIR}/rt" LEON2_NEWLIB_DIR="${LEON2_NEWLIB_DIR}")

# The host side of the QEMU runs: the demo workload, the pipe child and the image paths (also
# linked by tests/bench/bench_leon2_link.cpp).
add_library(gnc_leon2_link_testkit STATIC demo_workload.cpp pipe_child.cpp link_env.cpp)
target_compile_definitions(gnc_leon2_link_testkit PUBLIC EIGEN_DONT_VECTORIZE ${LEON2_PATH_DEFS})
target_include_directories(gnc_leon2_link_testkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gnc_leon2_link_testkit PUBLIC gnc_wire Eigen3::Eigen)

# (b)-(d) and the pipe loop: QEMU runs compared with the host build of the same code.
add_executable(gnc_leon2_qemu_tests qemu_test.cpp)
target_include_directories(gnc_leon2_qemu_tests PRIVATE ${LEON2_SCRIPTS}/plugin)
target_link_libraries(gnc_leon2_qemu_tests PRIVATE gnc_leon2_link_testkit GTest::gtest_main)
gtest_discover_tests(gnc_leon2_qemu_tests PROPERTIES FIXTURES_REQUIRED leon2_images)

# The guidance guest (scripts/leon2/build-guest.sh into BUILD/leon2, the folder gnc launch
# looks in) and the bridge tests: a host build of the guest (no QEMU), then user mode and bare
# metal against the native drag-tracking node (bridge_test.cpp).
add_test(NAME leon2_guest COMMAND ${LEON2_SCRIPTS}/build-guest.sh ${CMAKE_BINARY_DIR}/leon2)
set_tests_properties(leon2_guest PROPERTIES FIXTURES_SETUP leon2_guest FIXTURES_REQUIRED leon2_newlib TIMEOUT 600
  ENVIRONMENT "${LEON2_ENV}")
add_executable(gnc_guest_native ${LEON2_SCRIPTS}/guest/main.cpp host_console.c ${LEON2_SCRIPTS}/rt/markers.c)
target_include_directories(gnc_guest_native PRIVATE ${LEON2_SCRIPTS}/rt)
target_link_libraries(gnc_guest_native PRIVATE gnc_guest)
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(gnc_leon2_bridge_tests bridge_test.cpp)
target_compile_definitions(gnc_leon2_bridge_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GNC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_link_libraries(gnc_leon2_bridge_tests PRIVATE gnc_launch gnc_bench gnc_catalog_cache nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(gnc_leon2_bridge_tests gnc_guest_native gnc-bridge gnc-environment gnc-navigation
  gnc-trajectory-update)
gtest_discover_tests(gnc_leon2_bridge_tests PROPERTIES FIXTURES_REQUIRED leon2_guest TIMEOUT 300)
# The online update on the guest (mpl_leon2_two_dof): needs the scenario's `auto` catalog (the
# first run on a machine prepares it into the cache: a long timeout).
add_executable(gnc_leon2_update_tests bridge_update_test.cpp)
target_compile_definitions(gnc_leon2_update_tests PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GNC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_link_libraries(gnc_leon2_update_tests PRIVATE gnc_launch gnc_catalog_cache nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(gnc_leon2_update_tests gnc_guest_native gnc-bridge gnc-environment gnc-navigation)
gtest_discover_tests(gnc_leon2_update_tests PROPERTIES FIXTURES_REQUIRED leon2_guest TIMEOUT 900)

# The online feedback law on the guest (bench guest image, scripts/leon2/build-guest-bench.sh)
# against the host, on the rocket-car catalog.
add_test(NAME leon2_bench_guest COMMAND ${LEON2_SCRIPTS}/build-guest-bench.sh ${CMAKE_BINARY_DIR}/leon2)
set_tests_properties(leon2_bench_guest PROPERTIES FIXTURES_SETUP leon2_bench_guest FIXTURES_REQUIRED leon2_newlib
  TIMEOUT 900 ENVIRONMENT "${LEON2_ENV}")
add_executable(gnc_leon2_theta_tests theta_guest_test.cpp)
target_link_libraries(gnc_leon2_theta_tests PRIVATE gnc_bench gnc_feedback_analysis gnc_catalog_file GTest::gtest_main)
gtest_discover_tests(gnc_leon2_theta_tests PROPERTIES FIXTURES_REQUIRED leon2_bench_guest TIMEOUT 120)
