# Bus interface and the in-process bus (std only).
add_library(gnc_bus STATIC src/in_process_bus.cpp)
target_include_directories(gnc_bus PUBLIC include)
target_link_libraries(gnc_bus PUBLIC gnc_msg)
