# The entry problem on the host: transcription set-up (grid, bounds, initial guess, scaling),
# Ipopt solves of the nominal, objective split, RKF45 grid refinement (Remark 5.84),
# Algorithm 2 (sensitivity catalog), its metadata and plots.
find_package(nlohmann_json REQUIRED)
add_library(gnc_entry_ocp STATIC src/entry_nlp.cpp src/initial_guess.cpp src/objective_split.cpp src/nominal.cpp
            src/grid_refinement.cpp src/preparation.cpp src/preparation_report.cpp
            src/energy_nlp.cpp src/bound_activation.cpp)
target_include_directories(gnc_entry_ocp PUBLIC include)
target_link_libraries(gnc_entry_ocp PUBLIC gnc_entry gnc_ocp gnc_feedback_law gnc_catalog_file gnc_plot gnc_models_io
                      PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_entry_ocp)
