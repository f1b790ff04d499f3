# Portable models: constants, gravity, splines, atmosphere, aerodynamics, vehicle, equations of
# motion (std + Eigen only). The CSV loaders (file I/O, exceptions) are the host-only gnc_models_io.
add_library(gnc_models STATIC
  src/aero_table.cpp
  src/atmosphere.cpp
  src/atmosphere_model.cpp
  src/cubic_spline.cpp)
target_include_directories(gnc_models PUBLIC include)
target_link_libraries(gnc_models PUBLIC Eigen3::Eigen)

if(NOT GNC_PORTABLE_ONLY)
  add_library(gnc_models_io STATIC src/csv_loaders.cpp)
  target_link_libraries(gnc_models_io PUBLIC gnc_models PRIVATE gnc_input_file)
endif()
