# The layer rule of libs/layers.cmake (docs/architecture.md, "Layers") on small generated trees:
# a flight library that links anything but flight libraries and Eigen, a runtime library or a
# node executable that links an offline or tools library, stops the configuration, naming the
# target, the folder and the link; a tree that keeps the rule configures.
foreach(case flight_ok flight_links_runtime flight_links_package runtime_links_offline runtime_links_tools
    node_links_offline)
  add_test(NAME layers_${case} COMMAND ${CMAKE_COMMAND} -DCASE=${case}
    -DLAYERS=${PROJECT_SOURCE_DIR}/libs/layers.cmake -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${case}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/layer_rule_test.cmake)
endforeach()

# The node executables as built: no Ipopt, no ADOL-C, no offline or tools code.
add_test(NAME layers_node_executables COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/node_links_test.sh
  $<TARGET_FILE:gnc-environment> $<TARGET_FILE:gnc-navigation> $<TARGET_FILE:gnc-trajectory-update>
  $<TARGET_FILE:gnc-drag-tracking> $<TARGET_FILE:gnc-bridge>)
# Only the environment (CVODE truth) and the trajectory update (the predictor-corrector and the
# fixed reference's design flight run the truth simulation) load SUNDIALS.
add_test(NAME layers_node_executables_without_sundials COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/node_links_test.sh
  --no-sundials $<TARGET_FILE:gnc-navigation> $<TARGET_FILE:gnc-drag-tracking> $<TARGET_FILE:gnc-bridge>)
