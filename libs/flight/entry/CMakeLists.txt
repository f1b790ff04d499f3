# The Mars-entry optimal-control problem (thesis Problem 6.15) in the engine's problem concept,
# its parameter vector (6.12a), its planet model's name in a catalog, and the conversion of a transcription solution into the drag
# tracker's reference (portable: std + Eigen + gnc_models + gnc_sensitivity + gnc_msg).
add_library(gnc_entry STATIC src/parameters.cpp src/planet_model.cpp src/reference_output.cpp)
target_include_directories(gnc_entry PUBLIC include)
target_link_libraries(gnc_entry PUBLIC gnc_models gnc_sensitivity gnc_msg Eigen3::Eigen)
