#include "data_scanner.hpp"

#include "byte_cursor.hpp"
#include "gnc/mcap/compression.hpp"
#include "gnc/mcap/crc32.hpp"
#include "gnc/mcap/error.hpp"
#include "metadata_codec.hpp"
#include "record_codec.hpp"

namespace gnc::mcap {
namespace {

[[noreturn]] void fail(const InputFile& f, uint64_t offset, const std::string& what) {
  throw Error(f.path() + ": offset " + std::to_string(offset) + ": " + what);
}

void count(Statistics& st, const Message& m) {
  if (st.message_count == 0 || m.log_time < st.message_start_time)
    st.message_start_time = m.log_time;
  if (st.message_count == 0 || m.log_time > st.message_end_time) st.message_end_time = m.log_time;
  ++st.message_count;
  ++st.channel_message_counts[m.channel_id];
}

}  // namespace

RecordPrefix read_prefix(const InputFile& f, uint64_t offset, const char* what) {
  const std::vector<uint8_t> b = f.read(offset, kRecordPrefix, what);
  ByteCursor c(f.path(), offset, b.data(), b.size());
  RecordPrefix p;
  p.opcode = c.u8("record opcode");
  p.length = c.u64("record length");
  if (p.length > f.size() - offset - kRecordPrefix)
    fail(f, offset, std::string(what) + " length " + std::to_string(p.length) +
                        " runs past the end of the file (" + std::to_string(f.size()) +
                        " bytes): file truncated or corrupt");
  return p;
}

uint32_t crc_update_record(uint32_t crc, const RecordPrefix& p, const std::vector<uint8_t>& content) {
  uint8_t prefix[kRecordPrefix] = {p.opcode};
  for (int i = 0; i < 8; ++i) prefix[1 + i] = static_cast<uint8_t>(p.length >> (8 * i));
  return crc32_update(crc32_update(crc, prefix, kRecordPrefix), content.data(), content.size());
}

void Catalog::add(const Schema& s, const std::string& file, uint64_t offset) {
  if (s.id == 0) throw Error(file + ": offset " + std::to_string(offset) + ": schema id 0");
  auto [it, inserted] = schemas.emplace(s.id, s);
  if (!inserted && (it->second.name != s.name || it->second.encoding != s.encoding ||
                    it->second.data != s.data))
    throw Error(file + ": offset " + std::to_string(offset) + ": schema id " +
                std::to_string(s.id) + " redefined differently");
}

void Catalog::add(const Channel& c, const std::string& file, uint64_t offset) {
  auto [it, inserted] = channels.emplace(c.id, c);
  if (!inserted && (it->second.topic != c.topic || it->second.schema_id != c.schema_id ||
                    it->second.message_encoding != c.message_encoding))
    throw Error(file + ": offset " + std::to_string(offset) + ": channel id " +
                std::to_string(c.id) + " redefined differently");
}

Header read_header(const InputFile& f, uint64_t& end) {
  if (f.size() < sizeof kMagic) fail(f, 0, "file too short for the MCAP magic: not an MCAP file");
  const std::vector<uint8_t> magic = f.read(0, sizeof kMagic, "magic");
  for (size_t i = 0; i < sizeof kMagic; ++i)
    if (magic[i] != kMagic[i]) fail(f, 0, "bad magic: not an MCAP file (version 0)");
  const RecordPrefix p = read_prefix(f, sizeof kMagic, "header record");
  if (p.opcode != static_cast<uint8_t>(Opcode::Header))
    fail(f, sizeof kMagic, "expected the header record (opcode 0x01), found opcode " +
                               std::to_string(p.opcode));
  const uint64_t at = sizeof kMagic + kRecordPrefix;
  const std::vector<uint8_t> b = f.read(at, p.length, "header record");
  ByteCursor c(f.path(), at, b.data(), b.size());
  Header h = decode_header(c);
  end = at + p.length;
  return h;
}

std::vector<Message> read_chunk(const InputFile& f, uint64_t offset, uint64_t record_size,
                                Catalog& catalog) {
  const RecordPrefix p = read_prefix(f, offset, "chunk record");
  if (p.opcode != static_cast<uint8_t>(Opcode::Chunk))
    fail(f, offset, "expected a chunk record (opcode 0x06), found opcode " +
                        std::to_string(p.opcode));
  if (record_size != 0 && p.length + kRecordPrefix != record_size)
    fail(f, offset, "chunk record is " + std::to_string(p.length + kRecordPrefix) +
                        " bytes, its chunk index says " + std::to_string(record_size));
  const std::vector<uint8_t> b = f.read(offset + kRecordPrefix, p.length, "chunk record");
  ByteCursor c(f.path(), offset + kRecordPrefix, b.data(), b.size());
  return parse_chunk(f, offset, c, catalog, nullptr);
}

std::vector<Message> parse_chunk(const InputFile& f, uint64_t offset, ByteCursor& c,
                                 Catalog& catalog, ChunkView* view, bool require_channels) {
  const ChunkView v = decode_chunk(c);
  if (view) *view = v;
  const std::vector<uint8_t> raw =
      decompress(v.compression, v.records, static_cast<size_t>(v.records_size),
                 v.uncompressed_size, f.path(), v.records_offset);
  if (v.uncompressed_crc != 0) {
    const uint32_t crc = crc32(raw.data(), raw.size());
    if (crc != v.uncompressed_crc)
      fail(f, offset, "chunk CRC mismatch (stored " + std::to_string(v.uncompressed_crc) +
                          ", computed " + std::to_string(crc) + "): chunk is corrupt");
  }
  // Inside the chunk, offsets in messages are relative to the uncompressed records; errors name
  // the chunk's file offset and the position inside it.
  const std::string where = f.path() + ": chunk at offset " + std::to_string(offset) + ": records";
  std::vector<Message> out;
  ByteCursor r(where, 0, raw.data(), raw.size());
  while (!r.empty()) {
    const uint64_t rec_at = r.offset();
    const uint8_t op = r.u8("record opcode");
    ByteCursor content = r.sub(r.u64("record length"), "record content");
    switch (static_cast<Opcode>(op)) {
      case Opcode::Schema: catalog.add(decode_schema(content), where, rec_at); break;
      case Opcode::Channel: catalog.add(decode_channel(content), where, rec_at); break;
      case Opcode::Message: {
        Message m = decode_message(content);
        if (require_channels && !catalog.channels.count(m.channel_id))
          content.fail("message on unknown channel id " + std::to_string(m.channel_id));
        if (m.log_time < v.message_start_time || m.log_time > v.message_end_time)
          content.fail("message log_time " + std::to_string(m.log_time) +
                       " outside the chunk's time range");
        out.push_back(std::move(m));
        break;
      }
      default: break;  // other records are not expected in chunks; skipped as unknown
    }
  }
  return out;
}

ScanResult scan_data_section(const InputFile& f) {
  ScanResult res;
  uint64_t pos = 0;
  res.header = read_header(f, pos);
  res.data_crc_computed = crc32_update(0, f.read(0, pos, "header").data(), pos);
  // The schema, channel or metadata record just read, which a check record may follow.
  uint64_t checkable_at = 0;
  uint32_t checkable_crc = 0;
  const char* checkable = nullptr;
  while (true) {
    if (pos == f.size()) fail(f, pos, "file ends inside the data section: truncated");
    const RecordPrefix p = read_prefix(f, pos, "record");
    const auto op = static_cast<Opcode>(p.opcode);
    if (op == Opcode::Footer) break;  // data section without a data end record
    if (op == Opcode::Header) fail(f, pos, "second header record in the data section");
    const uint64_t at = pos + kRecordPrefix;
    const std::vector<uint8_t> b = f.read(at, p.length, "record");
    ByteCursor c(f.path(), at, b.data(), b.size());
    if (op == Opcode::DataEnd) {
      res.data_end_found = true;
      res.data_crc_stored = decode_data_end(c);
      break;
    }
    const char* was = checkable;
    checkable = nullptr;
    if (op == Opcode::Schema) {
      res.catalog.add(decode_schema(c), f.path(), pos);
      checkable = "schema";
    } else if (op == Opcode::Channel) {
      res.catalog.add(decode_channel(c), f.path(), pos);
      checkable = "channel";
    } else if (op == Opcode::Metadata) {
      decode_metadata(c);
      checkable = "metadata";
    } else if (op == Opcode::RecordCrc) {
      uint32_t stored = 0;
      if (decode_record_crc(c, stored) && (!was || stored != checkable_crc))
        fail(f, was ? checkable_at : pos,
             was ? std::string(was) + " record fails its check record's CRC (stored " +
                       std::to_string(stored) + ", computed " + std::to_string(checkable_crc) +
                       "): record is corrupt"
                 : std::string("check record follows no schema, channel or metadata record"));
    } else if (op == Opcode::Message) {
      const Message m = decode_message(c);
      if (!res.catalog.channels.count(m.channel_id))
        fail(f, pos, "message on unknown channel id " + std::to_string(m.channel_id));
      res.loose_messages.push_back(pos);
      count(res.stats, m);
    } else if (op == Opcode::Chunk) {
      ChunkView v;
      const std::vector<Message> msgs = parse_chunk(f, pos, c, res.catalog, &v);
      ChunkIndex ci;
      ci.message_start_time = v.message_start_time;
      ci.message_end_time = v.message_end_time;
      ci.chunk_start_offset = pos;
      ci.chunk_length = kRecordPrefix + p.length;
      ci.compression = v.compression;
      ci.compressed_size = v.records_size;
      ci.uncompressed_size = v.uncompressed_size;
      res.chunks.push_back(ci);
      ++res.stats.chunk_count;
      for (const Message& m : msgs) count(res.stats, m);
    }
    // Message indexes, attachments and unknown records need nothing here.
    if (checkable) {
      checkable_at = pos;
      checkable_crc = crc_update_record(0, p, b);
    }
    res.data_crc_computed = crc_update_record(res.data_crc_computed, p, b);
    pos = at + p.length;
  }
  res.data_end_offset = pos;
  res.stats.schema_count = static_cast<uint16_t>(res.catalog.schemas.size());
  res.stats.channel_count = static_cast<uint32_t>(res.catalog.channels.size());
  return res;
}

}  // namespace gnc::mcap
