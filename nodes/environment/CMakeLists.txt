add_executable(gnc-environment main.cpp)
target_link_libraries(gnc-environment PRIVATE gnc_launch)
