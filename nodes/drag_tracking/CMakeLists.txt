add_executable(gnc-drag-tracking main.cpp)
target_link_libraries(gnc-drag-tracking PRIVATE gnc_launch)
