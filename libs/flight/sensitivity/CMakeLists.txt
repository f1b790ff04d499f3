# Online real-time solution update (portable: std + Eigen): transcription layout (Appendix E),
# RK4 evaluation of the NLP constraints through templated dynamics, and Algorithm 1.
add_library(gnc_sensitivity STATIC src/layout.cpp src/realtime_update.cpp)
target_include_directories(gnc_sensitivity PUBLIC include)
target_link_libraries(gnc_sensitivity PUBLIC Eigen3::Eigen)
