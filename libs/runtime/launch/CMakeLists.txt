# Launcher: scenario validation, in-process runner, node processes over DDS, supervision (host).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
file(GLOB launch_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(gnc_launch STATIC ${launch_sources})
target_include_directories(gnc_launch PUBLIC include)
target_link_libraries(gnc_launch PUBLIC gnc_nodes gnc_scenario gnc_dds gnc_security gnc_recorder gnc_bridge PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_launch)
