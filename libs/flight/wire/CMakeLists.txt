# Guest-host wire format of the LEON2 link (portable: std only): big-endian byte packing,
# CRC-32, frames with a streaming decoder, and the guidance messages the guest exchanges.
add_library(gnc_wire STATIC src/crc32.cpp src/frame.cpp src/guest_messages.cpp)
target_include_directories(gnc_wire PUBLIC include)
target_link_libraries(gnc_wire PUBLIC gnc_msg gnc_guidance)
