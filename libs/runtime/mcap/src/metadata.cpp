#include "gnc/mcap/metadata.hpp"

#include "byte_cursor.hpp"
#include "data_scanner.hpp"
#include "gnc/mcap/error.hpp"
#include "input_file.hpp"
#include "metadata_codec.hpp"
#include "record_codec.hpp"

namespace gnc::mcap {

void encode(ByteBuffer& out, const Metadata& r) {
  out.u8(static_cast<uint8_t>(Opcode::Metadata));
  const size_t length_at = out.reserve(8);
  out.str(r.name);
  encode_string_map(out, r.metadata);
  out.patch_u64(length_at, out.size() - length_at - 8);
}

void encode_metadata_index(ByteBuffer& out, uint64_t offset, uint64_t length, const std::string& name) {
  out.u8(static_cast<uint8_t>(Opcode::MetadataIndex));
  const size_t length_at = out.reserve(8);
  out.u64(offset);
  out.u64(length);
  out.str(name);
  out.patch_u64(length_at, out.size() - length_at - 8);
}

Metadata decode_metadata(ByteCursor& r) {
  Metadata m;
  m.name = r.str("metadata name");
  m.metadata = decode_string_map(r, "metadata map");
  return m;
}

namespace {

std::vector<Metadata> read_metadata_from(const InputFile& f) {
  uint64_t pos = 0;
  read_header(f, pos);
  std::vector<Metadata> out;
  bool after_metadata = false;  // the record before is a metadata record ...
  uint32_t metadata_crc = 0;    // ... with this CRC
  uint64_t metadata_at = 0;
  while (pos < f.size()) {
    const RecordPrefix p = read_prefix(f, pos, "record");
    const auto op = static_cast<Opcode>(p.opcode);
    if (op == Opcode::DataEnd || op == Opcode::Footer) return out;
    const bool check = after_metadata;
    after_metadata = false;
    if (op == Opcode::Metadata || op == Opcode::RecordCrc) {
      const std::vector<uint8_t> b = f.read(pos + kRecordPrefix, p.length, "record");
      ByteCursor r(f.path(), pos + kRecordPrefix, b.data(), b.size());
      uint32_t stored = 0;
      if (op == Opcode::Metadata) {
        out.push_back(decode_metadata(r));
        after_metadata = true;
        metadata_crc = crc_update_record(0, p, b);
        metadata_at = pos;
      } else if (check && decode_record_crc(r, stored) && stored != metadata_crc) {
        throw Error(f.path() + ": offset " + std::to_string(metadata_at) +
                    ": metadata record fails its check record's CRC: record is corrupt");
      }
    }
    pos += kRecordPrefix + p.length;
  }
  throw Error(f.path() + ": offset " + std::to_string(pos) + ": file ends inside the data section: truncated");
}

}  // namespace

std::vector<Metadata> read_metadata(const std::string& path) { return read_metadata_from(InputFile(path)); }

std::vector<Metadata> read_metadata(const std::string& name, std::vector<uint8_t> bytes) {
  return read_metadata_from(InputFile(name, std::move(bytes)));
}

}  // namespace gnc::mcap
