# Host side of the LEON2 processor-in-the-loop guidance: the guest process (QEMU user mode over
# pipes, bare metal over a loopback TCP UART), the tracker set-up sent to the guest, and the
# bridge node that takes the drag-tracking node's place in the lockstep protocol.
add_library(gnc_bridge STATIC
  src/guest_image.cpp
  src/guest_link.cpp
  src/guest_process.cpp
  src/guest_session.cpp
  src/bridge_factory.cpp
  src/bridge_node.cpp
  src/link_stats.cpp
  src/tracker_setup.cpp
  src/update_setup.cpp)
target_include_directories(gnc_bridge PUBLIC include)
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(gnc_bridge PUBLIC gnc_wire gnc_guest gnc_nodes gnc_scenario gnc_bus PRIVATE gnc_catalog_file
  nlohmann_json::nlohmann_json)

# The LEON2 images (pure V8; need the SPARC cross compiler and newlib-source, which
# scripts/build.sh --leon2 installs before it builds this target): the guidance guest of
# guidance.target leon2-qemu and the bench guest of gnc bench leon2. Not part of ALL.
add_custom_target(gnc_leon2_guest
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/leon2/build-guest.sh ${CMAKE_BINARY_DIR}/leon2
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/leon2/build-guest-bench.sh ${CMAKE_BINARY_DIR}/leon2
  COMMENT "LEON2 guest images into ${CMAKE_BINARY_DIR}/leon2" USES_TERMINAL)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_bridge)
