add_executable(gnc-trajectory-update main.cpp)
target_link_libraries(gnc-trajectory-update PRIVATE gnc_launch)
