# Host-side analysis of the feedback law Theta: example catalog (rocket car), correction-space
# boundary search (Appendix H), benchmark driver.
add_library(gnc_feedback_analysis STATIC src/rocket_car_catalog.cpp)
target_include_directories(gnc_feedback_analysis PUBLIC include)
target_link_libraries(gnc_feedback_analysis PUBLIC gnc_feedback_law gnc_catalog_file gnc_rocket_car gnc_ocp)
