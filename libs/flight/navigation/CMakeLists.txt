# Model-parameter EKF (portable: std + Eigen).
add_library(gnc_navigation STATIC src/parameter_ekf.cpp)
target_include_directories(gnc_navigation PUBLIC include)
target_link_libraries(gnc_navigation PUBLIC Eigen3::Eigen)
