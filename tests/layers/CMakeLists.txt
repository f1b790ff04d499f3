# The layer rule of libs/layers.cmake (docs/architecture.md, "Layers") on small generated trees:
# a flight library that links anything but flight libraries and Eigen stops the configuration,
# naming the target, the folder and the link; a tree that keeps the rule configures.
foreach(case flight_ok flight_links_runtime flight_links_package)
  add_test(NAME layers_${case} COMMAND ${CMAKE_COMMAND} -DCASE=${case}
    -DLAYERS=${PROJECT_SOURCE_DIR}/libs/layers.cmake -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${case}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/layer_rule_test.cmake)
endforeach()
