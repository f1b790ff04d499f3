// Per-topic type facts for recorders (MCAP): the DDS type name, the IDL text of the type
// (idl/<Type>.idl, embedded at build time) and raw CDR serialisation through the generated
// PubSubType: bytes = 4-byte encapsulation header (00 01 00 00: CDR little endian) + CDR body.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::dds {

const char* type_name(msg::Topic t);  // e.g. "gnc::idl::Tick"
const char* idl_text(msg::Topic t);   // contents of idl/Tick.idl

// Serialises a message of any topic (the topic is the variant's alternative).
std::vector<std::uint8_t> serialize(const msg::Message& m);
// Restores a message of topic t; throws std::invalid_argument on bytes that do not decode.
msg::Message deserialize(msg::Topic t, const std::uint8_t* data, std::size_t size);
inline msg::Message deserialize(msg::Topic t, const std::vector<std::uint8_t>& bytes) {
  return deserialize(t, bytes.data(), bytes.size());
}

}  // namespace gnc::dds
