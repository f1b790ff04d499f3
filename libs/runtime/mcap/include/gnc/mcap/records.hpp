// MCAP records (mcap.dev specification, major version 0) as plain values. Times are nanoseconds.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace gnc::mcap {

// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n': first and last eight bytes of every file.
inline constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class Opcode : uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
  // Application extension (the specification reserves 0x80-0xFF for them; other readers skip
  // the record): gnc-mcap's CRC-32 of the record right before it, for the records that have no
  // CRC of their own outside chunks (schema, channel, metadata). Content: uint32 crc, String
  // kRecordCrcTag.
  RecordCrc = 0x80,
};

inline constexpr const char* kRecordCrcTag = "gnc.crc32";

enum class Compression { None, Lz4, Zstd };
// The chunk `compression` string of the specification: "", "lz4", "zstd".
const char* compression_name(Compression c);

struct Header {
  std::string profile;
  std::string library;
};

struct Footer {
  uint64_t summary_start = 0;         // 0: no summary section
  uint64_t summary_offset_start = 0;  // 0: no summary offset section
  uint32_t summary_crc = 0;           // 0: not computed
};

struct Schema {
  uint16_t id = 0;  // 1.. (0 means "no schema" in a channel)
  std::string name;
  std::string encoding;
  std::vector<uint8_t> data;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};

struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  std::vector<uint8_t> data;
};

struct ChunkIndex {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t chunk_start_offset = 0;  // file offset of the chunk record's opcode
  uint64_t chunk_length = 0;        // whole chunk record, opcode and length included
  std::map<uint16_t, uint64_t> message_index_offsets;  // channel -> file offset of its index
  uint64_t message_index_length = 0;  // all message index records after the chunk
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

struct SummaryOffset {
  uint8_t group_opcode = 0;
  uint64_t group_start = 0;
  uint64_t group_length = 0;
};

}  // namespace gnc::mcap
