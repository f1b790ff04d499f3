# The guidance program of the LEON2 guest: the drag-tracking node's job and, with UpdateSetup,
# the trajectory-update node's online update (libs/flight/trajectory_update) over the wire
# format (libs/flight/wire), as a frame-in/frames-out class that the guest's main loop
# (scripts/leon2/guest/main.cpp), the bridge's host fallback and the host tests drive.
add_library(gnc_guest STATIC src/guest_tracker.cpp)
target_include_directories(gnc_guest PUBLIC include)
target_link_libraries(gnc_guest PUBLIC gnc_trajectory_update gnc_wire gnc_guidance gnc_feedback_law gnc_entry gnc_msg)
