# The scenario's sensitivity catalog: `auto` prepared on first use (Algorithm 2) and cached by
# the key of what it depends on; the scenario loader that resolves it before any node starts.
add_library(gnc_catalog_cache STATIC src/catalog_cache.cpp)
target_include_directories(gnc_catalog_cache PUBLIC include)
target_link_libraries(gnc_catalog_cache PUBLIC gnc_scenario PRIVATE gnc_nodes gnc_entry_ocp gnc_catalog_file)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_catalog_cache)
