add_executable(gnc-bridge main.cpp)
target_link_libraries(gnc-bridge PRIVATE gnc_launch gnc_bridge)
