# The node classes over a Bus, the lockstep protocol, the run log (host).
find_package(nlohmann_json 3.10 REQUIRED)
file(GLOB nodes_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(gnc_nodes STATIC ${nodes_sources})
target_include_directories(gnc_nodes PUBLIC include)
target_link_libraries(gnc_nodes PUBLIC gnc_bus gnc_msg gnc_sim gnc_guidance gnc_trajectory_update gnc_navigation gnc_scenario
  gnc_models gnc_models_io gnc_random gnc_entry gnc_feedback_law PRIVATE gnc_catalog_file nlohmann_json::nlohmann_json)
