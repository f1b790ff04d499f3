# The on-board trajectory-update laws: the online sensitivity update of mode `sensitivity`
# (Theta on the catalog, Section 6.4), its terminal target and the energy re-anchoring of a
# partial step. Run by the native trajectory-update node and by the LEON2 guest alike.
add_library(gnc_trajectory_update STATIC src/energy_anchor.cpp src/online_update.cpp src/online_update_target.cpp)
target_include_directories(gnc_trajectory_update PUBLIC include)
target_link_libraries(gnc_trajectory_update PUBLIC gnc_feedback_law gnc_entry gnc_guidance gnc_sensitivity gnc_models gnc_msg)
