# The guidance program of the LEON2 guest (portable): the drag-tracking node's job and the
# trajectory-update node's online update (Theta on the catalog) over the wire format
# (libs/wire), as a frame-in/frames-out class that the guest's main loop
# (scripts/leon2/guest/main.cpp) and the host tests drive.
add_library(gnc_guidance_guest STATIC src/energy_anchor.cpp src/guest_tracker.cpp src/online_update.cpp
            src/online_update_target.cpp)
target_include_directories(gnc_guidance_guest PUBLIC include)
target_link_libraries(gnc_guidance_guest PUBLIC gnc_wire gnc_guidance gnc_feedback_law gnc_entry gnc_sensitivity gnc_models gnc_msg)
