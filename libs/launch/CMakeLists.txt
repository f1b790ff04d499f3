# Launcher: scenario validation, in-process runner, process supervision, outputs (host).
file(GLOB launch_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(gnc_launch STATIC ${launch_sources})
target_include_directories(gnc_launch PUBLIC include)
target_link_libraries(gnc_launch PUBLIC gnc_nodes_logic gnc_scenario)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_launch)
