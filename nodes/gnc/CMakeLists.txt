# The gnc command line. Subcommands are the cmd_*.cpp files here; the libraries they need are
# collected in the global property GNC_CLI_LIBS, which library folders append to:
#   set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_ocp)
find_package(CLI11 REQUIRED)
file(GLOB cmd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
if(NOT GNC_ONLY STREQUAL "")  # developer aid: only the commands GNC_ONLY names, e.g. "cmd_launch"
  list(FILTER cmd_sources INCLUDE REGEX "${GNC_ONLY}")
endif()
add_executable(gnc main.cpp ${cmd_sources})
get_property(cli_libs GLOBAL PROPERTY GNC_CLI_LIBS)
target_link_libraries(gnc PRIVATE CLI11::CLI11 ${cli_libs})
