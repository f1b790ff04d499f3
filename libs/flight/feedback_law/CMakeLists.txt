# The online feedback law Theta (thesis Algorithm 3) and the sensitivity catalog format
# (portable: std + Eigen + gnc_sensitivity; gnc_wire for the big-endian packing and CRC-32).
# gnc_catalog_file adds the host file helpers.
add_library(gnc_feedback_law STATIC
  src/catalog_decode.cpp src/catalog_encode.cpp src/catalog_validate.cpp
  src/nearest_reference.cpp src/norm_weights.cpp src/reference_interpolation.cpp src/theta.cpp)
target_include_directories(gnc_feedback_law PUBLIC include)
target_link_libraries(gnc_feedback_law PUBLIC gnc_sensitivity Eigen3::Eigen PRIVATE gnc_wire)

if(NOT GNC_PORTABLE_ONLY)
  add_library(gnc_catalog_file STATIC src/catalog_file.cpp)
  target_link_libraries(gnc_catalog_file PUBLIC gnc_feedback_law PRIVATE gnc_input_file)
endif()
