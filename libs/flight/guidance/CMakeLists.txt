# Drag-tracking guidance and the attitude loop's law (portable: std + Eigen + gnc_models + gnc_msg).
add_library(gnc_guidance STATIC
  src/attitude_loop.cpp
  src/bank_magnitude.cpp
  src/blend_gain.cpp
  src/drag_law.cpp
  src/drag_tracker.cpp
  src/drag_tracker_config.cpp
  src/guidance_model.cpp
  src/lateral_logic.cpp
  src/miss_distance.cpp
  src/natural_spline.cpp
  src/reference_profile.cpp
  src/tracking_gains.cpp)
target_include_directories(gnc_guidance PUBLIC include)
target_link_libraries(gnc_guidance PUBLIC gnc_models gnc_msg Eigen3::Eigen)
