# The rocket car (thesis Problem 5.19) and its study (Sections 5.4-5.5, Table 5.1).
find_package(nlohmann_json REQUIRED)
add_library(gnc_rocket_car STATIC src/study.cpp)
target_include_directories(gnc_rocket_car PUBLIC include)
target_link_libraries(gnc_rocket_car PUBLIC gnc_ocp gnc_sensitivity PRIVATE nlohmann_json::nlohmann_json)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_rocket_car)
