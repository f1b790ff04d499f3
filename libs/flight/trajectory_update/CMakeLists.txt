# The on-board trajectory-update laws: the online sensitivity update of mode `sensitivity`
# (Theta on the catalog, Section 6.4), its terminal target and the energy re-anchoring of a
# partial step; the numeric predictor-corrector of mode `predictor_corrector` and of the hybrid's
# fallback (Section 3.2.2) with the bank-profile fit it shares with the fixed design; the
# asynchronous update trigger and the verdict text. Run by the native trajectory-update node and
# by the LEON2 guest alike.
add_library(gnc_trajectory_update STATIC src/bank_profile.cpp src/energy_anchor.cpp src/online_update.cpp
  src/online_update_target.cpp src/predictor_corrector.cpp src/update_trigger.cpp src/update_verdict.cpp)
target_include_directories(gnc_trajectory_update PUBLIC include)
target_link_libraries(gnc_trajectory_update PUBLIC gnc_feedback_law gnc_entry gnc_guidance gnc_sensitivity gnc_models gnc_msg)
