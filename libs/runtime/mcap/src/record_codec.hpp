// Encoding of whole records (opcode, uint64 content length, content) and decoding of record
// contents, field by field as the MCAP specification lays them out.
#pragma once

#include <map>
#include <string>

#include "byte_buffer.hpp"
#include "byte_cursor.hpp"
#include "gnc/mcap/records.hpp"

namespace gnc::mcap {

// Size of a record's opcode and length prefix.
inline constexpr uint64_t kRecordPrefix = 9;
// The Footer and DataEnd records have fixed sizes, prefix included.
inline constexpr uint64_t kFooterRecordSize = kRecordPrefix + 20;
inline constexpr uint64_t kDataEndRecordSize = kRecordPrefix + 4;

void encode(ByteBuffer& out, const Header& r);
void encode(ByteBuffer& out, const Footer& r);
void encode(ByteBuffer& out, const Schema& r);
void encode(ByteBuffer& out, const Channel& r);
void encode_message(ByteBuffer& out, uint16_t channel_id, uint32_t sequence, uint64_t log_time,
                    uint64_t publish_time, const uint8_t* data, size_t size);
void encode(ByteBuffer& out, const ChunkIndex& r);
void encode(ByteBuffer& out, const Statistics& r);
void encode(ByteBuffer& out, const SummaryOffset& r);
void encode_data_end(ByteBuffer& out, uint32_t data_section_crc);
// The check record that follows a schema, channel or metadata record outside chunks: the CRC-32
// of that record's bytes (opcode, length, content).
void encode_record_crc(ByteBuffer& out, uint32_t crc);
// True when the content is a gnc-mcap check record (tag included); sets crc.
bool decode_record_crc(ByteCursor& c, uint32_t& crc);
// A message index record: channel and (log time, offset in the chunk's records) pairs.
void encode_message_index(ByteBuffer& out, uint16_t channel_id,
                          const std::vector<std::pair<uint64_t, uint64_t>>& entries);

void encode_string_map(ByteBuffer& out, const std::map<std::string, std::string>& m);
// A Map<string, string> field (`what` names it in errors).
std::map<std::string, std::string> decode_string_map(ByteCursor& c, const char* what);

Header decode_header(ByteCursor& c);
Footer decode_footer(ByteCursor& c);
Schema decode_schema(ByteCursor& c);
Channel decode_channel(ByteCursor& c);
Message decode_message(ByteCursor& c);
ChunkIndex decode_chunk_index(ByteCursor& c);
Statistics decode_statistics(ByteCursor& c);
SummaryOffset decode_summary_offset(ByteCursor& c);
uint32_t decode_data_end(ByteCursor& c);

// A chunk record's fields; `records` points into the cursor's buffer.
struct ChunkView {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;
  std::string compression;
  const uint8_t* records = nullptr;
  uint64_t records_size = 0;
  uint64_t records_offset = 0;  // file offset of records[0]
};
ChunkView decode_chunk(ByteCursor& c);

}  // namespace gnc::mcap
