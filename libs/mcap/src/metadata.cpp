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
  const size_t map_at = out.reserve(4);
  for (const auto& [k, v] : r.metadata) {
    out.str(k);
    out.str(v);
  }
  out.patch_u32(map_at, static_cast<uint32_t>(out.size() - map_at - 4));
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

namespace {

std::vector<Metadata> read_metadata_from(const InputFile& f) {
  uint64_t pos = 0;
  read_header(f, pos);
  std::vector<Metadata> out;
  while (pos < f.size()) {
    const std::vector<uint8_t> p = f.read(pos, kRecordPrefix, "record");
    ByteCursor c(f.path(), pos, p.data(), p.size());
    const auto op = static_cast<Opcode>(c.u8("record opcode"));
    const uint64_t length = c.u64("record length");
    if (length > f.size() - pos - kRecordPrefix)
      throw Error(f.path() + ": offset " + std::to_string(pos) + ": record of " + std::to_string(length) +
                  " bytes runs past the end of the file (truncated)");
    if (op == Opcode::DataEnd || op == Opcode::Footer) return out;
    if (op == Opcode::Metadata) {
      const std::vector<uint8_t> b = f.read(pos + kRecordPrefix, length, "metadata record");
      ByteCursor r(f.path(), pos + kRecordPrefix, b.data(), b.size());
      Metadata m;
      m.name = r.str("metadata name");
      ByteCursor map = r.sub(r.u32("metadata map length"), "metadata map");
      while (!map.empty()) {
        std::string k = map.str("metadata key");
        m.metadata[k] = map.str("metadata value");
      }
      out.push_back(std::move(m));
    }
    pos += kRecordPrefix + length;
  }
  throw Error(f.path() + ": offset " + std::to_string(pos) + ": file ends inside the data section: truncated");
}

}  // namespace

std::vector<Metadata> read_metadata(const std::string& path) { return read_metadata_from(InputFile(path)); }

std::vector<Metadata> read_metadata(const std::string& name, std::vector<uint8_t> bytes) {
  return read_metadata_from(InputFile(name, std::move(bytes)));
}

}  // namespace gnc::mcap
