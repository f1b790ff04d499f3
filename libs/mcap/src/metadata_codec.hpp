// Encoding of metadata and metadata index records (metadata.cpp), for the writer.
#pragma once

#include <cstdint>
#include <string>

#include "byte_buffer.hpp"
#include "gnc/mcap/metadata.hpp"

namespace gnc::mcap {

void encode(ByteBuffer& out, const Metadata& r);
void encode_metadata_index(ByteBuffer& out, uint64_t offset, uint64_t length, const std::string& name);

}  // namespace gnc::mcap
