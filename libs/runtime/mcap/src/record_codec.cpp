#include "record_codec.hpp"

#include <string>

namespace gnc::mcap {
namespace {

// Opens a record: opcode and a length placeholder; returns where the length goes.
size_t begin(ByteBuffer& out, Opcode op) {
  out.u8(static_cast<uint8_t>(op));
  return out.reserve(8);
}
void end(ByteBuffer& out, size_t length_at) {
  out.patch_u64(length_at, out.size() - length_at - 8);
}

}  // namespace

const char* compression_name(Compression c) {
  switch (c) {
    case Compression::Lz4: return "lz4";
    case Compression::Zstd: return "zstd";
    case Compression::None: break;
  }
  return "";
}

void encode(ByteBuffer& out, const Header& r) {
  const size_t at = begin(out, Opcode::Header);
  out.str(r.profile);
  out.str(r.library);
  end(out, at);
}

void encode(ByteBuffer& out, const Footer& r) {
  const size_t at = begin(out, Opcode::Footer);
  out.u64(r.summary_start);
  out.u64(r.summary_offset_start);
  out.u32(r.summary_crc);
  end(out, at);
}

void encode(ByteBuffer& out, const Schema& r) {
  const size_t at = begin(out, Opcode::Schema);
  out.u16(r.id);
  out.str(r.name);
  out.str(r.encoding);
  out.blob32(r.data);
  end(out, at);
}

void encode(ByteBuffer& out, const Channel& r) {
  const size_t at = begin(out, Opcode::Channel);
  out.u16(r.id);
  out.u16(r.schema_id);
  out.str(r.topic);
  out.str(r.message_encoding);
  encode_string_map(out, r.metadata);
  end(out, at);
}

void encode_string_map(ByteBuffer& out, const std::map<std::string, std::string>& m) {
  const size_t map_at = out.reserve(4);
  for (const auto& [k, v] : m) {
    out.str(k);
    out.str(v);
  }
  out.patch_u32(map_at, static_cast<uint32_t>(out.size() - map_at - 4));
}

void encode_message(ByteBuffer& out, uint16_t channel_id, uint32_t sequence, uint64_t log_time,
                    uint64_t publish_time, const uint8_t* data, size_t size) {
  out.u8(static_cast<uint8_t>(Opcode::Message));
  out.u64(2 + 4 + 8 + 8 + size);
  out.u16(channel_id);
  out.u32(sequence);
  out.u64(log_time);
  out.u64(publish_time);
  out.raw(data, size);
}

void encode(ByteBuffer& out, const ChunkIndex& r) {
  const size_t at = begin(out, Opcode::ChunkIndex);
  out.u64(r.message_start_time);
  out.u64(r.message_end_time);
  out.u64(r.chunk_start_offset);
  out.u64(r.chunk_length);
  out.u32(static_cast<uint32_t>(r.message_index_offsets.size() * 10));
  for (const auto& [ch, off] : r.message_index_offsets) {
    out.u16(ch);
    out.u64(off);
  }
  out.u64(r.message_index_length);
  out.str(r.compression);
  out.u64(r.compressed_size);
  out.u64(r.uncompressed_size);
  end(out, at);
}

void encode(ByteBuffer& out, const Statistics& r) {
  const size_t at = begin(out, Opcode::Statistics);
  out.u64(r.message_count);
  out.u16(r.schema_count);
  out.u32(r.channel_count);
  out.u32(r.attachment_count);
  out.u32(r.metadata_count);
  out.u32(r.chunk_count);
  out.u64(r.message_start_time);
  out.u64(r.message_end_time);
  out.u32(static_cast<uint32_t>(r.channel_message_counts.size() * 10));
  for (const auto& [ch, n] : r.channel_message_counts) {
    out.u16(ch);
    out.u64(n);
  }
  end(out, at);
}

void encode(ByteBuffer& out, const SummaryOffset& r) {
  const size_t at = begin(out, Opcode::SummaryOffset);
  out.u8(r.group_opcode);
  out.u64(r.group_start);
  out.u64(r.group_length);
  end(out, at);
}

void encode_data_end(ByteBuffer& out, uint32_t data_section_crc) {
  const size_t at = begin(out, Opcode::DataEnd);
  out.u32(data_section_crc);
  end(out, at);
}

void encode_record_crc(ByteBuffer& out, uint32_t crc) {
  const size_t at = begin(out, Opcode::RecordCrc);
  out.u32(crc);
  out.str(kRecordCrcTag);
  end(out, at);
}

bool decode_record_crc(ByteCursor& c, uint32_t& crc) {
  if (c.remaining() != 4 + 4 + std::char_traits<char>::length(kRecordCrcTag)) return false;
  crc = c.u32("record crc");
  return c.str("record crc tag") == kRecordCrcTag;
}

void encode_message_index(ByteBuffer& out, uint16_t channel_id,
                          const std::vector<std::pair<uint64_t, uint64_t>>& entries) {
  const size_t at = begin(out, Opcode::MessageIndex);
  out.u16(channel_id);
  out.u32(static_cast<uint32_t>(entries.size() * 16));
  for (const auto& [t, off] : entries) {
    out.u64(t);
    out.u64(off);
  }
  end(out, at);
}

Header decode_header(ByteCursor& c) {
  Header r;
  r.profile = c.str("header profile");
  r.library = c.str("header library");
  return r;
}

Footer decode_footer(ByteCursor& c) {
  Footer r;
  r.summary_start = c.u64("footer summary_start");
  r.summary_offset_start = c.u64("footer summary_offset_start");
  r.summary_crc = c.u32("footer summary_crc");
  return r;
}

Schema decode_schema(ByteCursor& c) {
  Schema r;
  r.id = c.u16("schema id");
  r.name = c.str("schema name");
  r.encoding = c.str("schema encoding");
  const uint32_t n = c.u32("schema data length");
  r.data = c.bytes(n, "schema data");
  return r;
}

Channel decode_channel(ByteCursor& c) {
  Channel r;
  r.id = c.u16("channel id");
  r.schema_id = c.u16("channel schema_id");
  r.topic = c.str("channel topic");
  r.message_encoding = c.str("channel message_encoding");
  r.metadata = decode_string_map(c, "channel metadata");
  return r;
}

std::map<std::string, std::string> decode_string_map(ByteCursor& c, const char* what) {
  std::map<std::string, std::string> out;
  ByteCursor m = c.sub(c.u32(what), what);
  while (!m.empty()) {
    std::string k = m.str(what);
    out[k] = m.str(what);
  }
  return out;
}

Message decode_message(ByteCursor& c) {
  Message r;
  r.channel_id = c.u16("message channel_id");
  r.sequence = c.u32("message sequence");
  r.log_time = c.u64("message log_time");
  r.publish_time = c.u64("message publish_time");
  r.data = c.bytes(c.remaining(), "message data");
  return r;
}

ChunkIndex decode_chunk_index(ByteCursor& c) {
  ChunkIndex r;
  r.message_start_time = c.u64("chunk index message_start_time");
  r.message_end_time = c.u64("chunk index message_end_time");
  r.chunk_start_offset = c.u64("chunk index chunk_start_offset");
  r.chunk_length = c.u64("chunk index chunk_length");
  ByteCursor m = c.sub(c.u32("chunk index offsets length"), "chunk index message_index_offsets");
  while (!m.empty()) {
    const uint16_t ch = m.u16("chunk index channel");
    r.message_index_offsets[ch] = m.u64("chunk index message index offset");
  }
  r.message_index_length = c.u64("chunk index message_index_length");
  r.compression = c.str("chunk index compression");
  r.compressed_size = c.u64("chunk index compressed_size");
  r.uncompressed_size = c.u64("chunk index uncompressed_size");
  return r;
}

Statistics decode_statistics(ByteCursor& c) {
  Statistics r;
  r.message_count = c.u64("statistics message_count");
  r.schema_count = c.u16("statistics schema_count");
  r.channel_count = c.u32("statistics channel_count");
  r.attachment_count = c.u32("statistics attachment_count");
  r.metadata_count = c.u32("statistics metadata_count");
  r.chunk_count = c.u32("statistics chunk_count");
  r.message_start_time = c.u64("statistics message_start_time");
  r.message_end_time = c.u64("statistics message_end_time");
  ByteCursor m = c.sub(c.u32("statistics counts length"), "statistics channel_message_counts");
  while (!m.empty()) {
    const uint16_t ch = m.u16("statistics channel");
    r.channel_message_counts[ch] = m.u64("statistics channel count");
  }
  return r;
}

SummaryOffset decode_summary_offset(ByteCursor& c) {
  SummaryOffset r;
  r.group_opcode = c.u8("summary offset group_opcode");
  r.group_start = c.u64("summary offset group_start");
  r.group_length = c.u64("summary offset group_length");
  return r;
}

uint32_t decode_data_end(ByteCursor& c) { return c.u32("data end data_section_crc"); }

ChunkView decode_chunk(ByteCursor& c) {
  ChunkView r;
  r.message_start_time = c.u64("chunk message_start_time");
  r.message_end_time = c.u64("chunk message_end_time");
  r.uncompressed_size = c.u64("chunk uncompressed_size");
  r.uncompressed_crc = c.u32("chunk uncompressed_crc");
  r.compression = c.str("chunk compression");
  r.records_size = c.u64("chunk records length");
  r.records_offset = c.offset();
  r.records = c.here();
  c.skip(r.records_size, "chunk records");
  return r;
}

}  // namespace gnc::mcap
