# Host-side analysis of the feedback law Theta: example catalog (rocket car), problem registry
# (G(z, p) for a catalog), Theta benchmark, correction-space boundary search (Appendix H).
find_package(nlohmann_json REQUIRED)
add_library(gnc_feedback_analysis STATIC src/boundary_search.cpp src/correction_space.cpp src/entry_support.cpp
  src/problem_registry.cpp src/theta_scan.cpp
  src/rocket_car_catalog.cpp src/theta_benchmark.cpp)
target_include_directories(gnc_feedback_analysis PUBLIC include)
target_link_libraries(gnc_feedback_analysis PUBLIC gnc_feedback_law gnc_catalog_file gnc_rocket_car gnc_ocp gnc_plot
  gnc_entry gnc_entry_ocp gnc_nodes gnc_scenario
  PRIVATE nlohmann_json::nlohmann_json)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_feedback_analysis)
