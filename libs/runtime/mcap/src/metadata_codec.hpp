// Encoding and decoding of metadata and metadata index records (metadata.cpp).
#pragma once

#include <cstdint>
#include <string>

#include "byte_buffer.hpp"
#include "byte_cursor.hpp"
#include "gnc/mcap/metadata.hpp"

namespace gnc::mcap {

void encode(ByteBuffer& out, const Metadata& r);
void encode_metadata_index(ByteBuffer& out, uint64_t offset, uint64_t length, const std::string& name);
Metadata decode_metadata(ByteCursor& c);

}  // namespace gnc::mcap
