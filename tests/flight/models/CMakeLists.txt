# Tests of the portable models library (and its host-only CSV loaders). ADOL-C is linked for the
# adouble compatibility test only.
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ADOLC REQUIRED IMPORTED_TARGET adolc)
include(GoogleTest)
file(GLOB models_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(gnc_models_tests ${models_test_sources})
target_link_libraries(gnc_models_tests PRIVATE gnc_models gnc_models_io PkgConfig::ADOLC GTest::gtest_main)
gtest_discover_tests(gnc_models_tests TEST_PREFIX "models.")
