# The measurements behind `gnc bench launch` (dynamics rate, in-process against distributed wall
# time) and `gnc bench leon2` (Table 6.6 on the LEON2 guest: instruction counts through the
# icount plugin, Theta on the bench guest, the predictor-corrector on the guidance guest). The Google Benchmark executables are in tests/bench.
find_package(nlohmann_json 3.10 REQUIRED)
add_library(gnc_bench STATIC
  src/launch_benchmark.cpp
  src/leon2_benchmark.cpp
  src/leon2_predictor_rows.cpp
  src/leon2_theta_rows.cpp
  src/leon2_tools.cpp
  src/theta_on_guest.cpp)
target_include_directories(gnc_bench PUBLIC include)
target_link_libraries(gnc_bench PUBLIC gnc_bridge gnc_launch gnc_feedback_law gnc_wire
  PRIVATE gnc_catalog_cache gnc_feedback_analysis gnc_catalog_file gnc_nodes gnc_sim nlohmann_json::nlohmann_json)
target_compile_definitions(gnc_bench PRIVATE GNC_LEON2_SCRIPTS="${CMAKE_SOURCE_DIR}/scripts/leon2")
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_bench)
