add_executable(gnc-navigation main.cpp)
target_link_libraries(gnc-navigation PRIVATE gnc_launch)
