find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gnc_plot_tests plot_test.cpp)
target_link_libraries(gnc_plot_tests PRIVATE gnc_plot GTest::gtest_main)
target_include_directories(gnc_plot_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/tools/plot/src)  # gnuplot_script.hpp
gtest_discover_tests(gnc_plot_tests)
