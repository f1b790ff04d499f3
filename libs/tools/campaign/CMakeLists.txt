# Monte Carlo campaign (docs/montecarlo.md): dispersions, guidance modes, parallel runner,
# statistics, cases.csv / summary.json, resumable campaign folders, worker processes, shards
# and merge (host).
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
file(GLOB campaign_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(gnc_campaign STATIC ${campaign_sources})
target_include_directories(gnc_campaign PUBLIC include)
target_link_libraries(gnc_campaign PUBLIC gnc_launch gnc_nodes gnc_oracle gnc_scenario gnc_random gnc_catalog_cache
  PRIVATE gnc_plot nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(gnc_campaign PRIVATE GNC_VERSION="${PROJECT_VERSION}")  # campaign.json
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_campaign)
