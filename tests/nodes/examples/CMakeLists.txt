# The example external nodes of nodes/examples fly a launch in the drag-tracking role, byte for
# byte like the built-in law in process (external_drag_tracker_test.sh: the cases).
foreach(case fastdds-secured fastdds-off cyclone-off foreign-claimant claimant-only)
  add_test(NAME ExternalDragTracker.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/external_drag_tracker_test.sh ${case} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(ExternalDragTracker.${case} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS "launch;external")
endforeach()
