# Scenario YAML: parse, validate (file:line:column: key path), defaults, dump (host only).
find_package(yaml-cpp REQUIRED)
add_library(gnc_scenario STATIC
  src/compare.cpp
  src/derived.cpp
  src/dump.cpp
  src/enum_names.cpp
  src/input_files.cpp
  src/keys.cpp
  src/load.cpp
  src/parse_sections.cpp
  src/scalar_text.cpp
  src/scenario_error.cpp
  src/section_reader.cpp
  src/suggest.cpp
  src/validate.cpp
  src/value_kinds.cpp)
target_include_directories(gnc_scenario PUBLIC include PRIVATE src)
target_link_libraries(gnc_scenario PUBLIC yaml-cpp PRIVATE gnc_input_file gnc_models gnc_models_io)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_scenario)
