# Example external nodes (docs/topics.md, "Writing your own node"): processes that play a node
# role in a launch started with `gnc launch SCENARIO --external ROLE`, built as a user would build
# them, from idl/ and a DDS vendor's packages only (no library of this project).
add_subdirectory(drag_tracker_fastdds)
add_subdirectory(drag_tracker_cyclone)
