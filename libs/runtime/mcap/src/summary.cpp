#include "summary.hpp"

#include "byte_cursor.hpp"
#include "gnc/mcap/crc32.hpp"
#include "gnc/mcap/error.hpp"
#include "record_codec.hpp"

namespace gnc::mcap {
namespace {

[[noreturn]] void fail(const InputFile& f, uint64_t offset, const std::string& what) {
  throw Error(f.path() + ": offset " + std::to_string(offset) + ": " + what);
}

}  // namespace

Footer read_footer(const InputFile& f, uint64_t header_end) {
  const uint64_t tail = kFooterRecordSize + sizeof kMagic;
  const std::string unfinished =
      ": the file is truncated or was never closed (`gnc bag recover " + f.path() +
      "` rebuilds it from its complete chunks)";
  if (f.size() < header_end + tail)
    fail(f, f.size(), "file too short for a footer" + unfinished);
  const uint64_t at = f.size() - tail;
  const std::vector<uint8_t> b = f.read(at, tail, "footer");
  for (size_t i = 0; i < sizeof kMagic; ++i)
    if (b[kFooterRecordSize + i] != kMagic[i])
      fail(f, f.size() - sizeof kMagic, "no closing magic" + unfinished);
  ByteCursor c(f.path(), at, b.data(), kFooterRecordSize);
  if (c.u8("footer opcode") != static_cast<uint8_t>(Opcode::Footer) ||
      c.u64("footer length") != kFooterRecordSize - kRecordPrefix)
    fail(f, at, "no footer record before the closing magic" + unfinished);
  return decode_footer(c);
}

SummarySection read_summary(const InputFile& f, uint64_t header_end, const Footer& ft) {
  SummarySection s;
  const uint64_t footer_at = f.size() - kFooterRecordSize - sizeof kMagic;
  if (ft.summary_start < header_end + kDataEndRecordSize || ft.summary_start > footer_at)
    fail(f, footer_at, "footer summary_start " + std::to_string(ft.summary_start) +
                           " lies outside the file's data");
  if (ft.summary_offset_start != 0 &&
      (ft.summary_offset_start < ft.summary_start || ft.summary_offset_start > footer_at))
    fail(f, footer_at, "footer summary_offset_start " + std::to_string(ft.summary_offset_start) +
                           " lies outside the summary");
  s.data_end_offset = ft.summary_start - kDataEndRecordSize;
  const std::vector<uint8_t> de = f.read(s.data_end_offset, kDataEndRecordSize, "data end");
  if (de[0] != static_cast<uint8_t>(Opcode::DataEnd))
    fail(f, s.data_end_offset, "expected the data end record before the summary");
  // Summary CRC: summary and summary offset sections, then the footer up to its CRC field.
  const std::vector<uint8_t> sum = f.read(ft.summary_start, footer_at - ft.summary_start, "summary");
  if (ft.summary_crc != 0) {
    uint32_t crc = crc32(sum.data(), sum.size());
    const std::vector<uint8_t> fp = f.read(footer_at, kFooterRecordSize - 4, "footer");
    crc = crc32_update(crc, fp.data(), fp.size());
    if (crc != ft.summary_crc)
      fail(f, ft.summary_start, "summary CRC mismatch (stored " + std::to_string(ft.summary_crc) +
                                    ", computed " + std::to_string(crc) + "): summary is corrupt");
  }
  ByteCursor c(f.path(), ft.summary_start, sum.data(), sum.size());
  while (!c.empty()) {
    const uint64_t rec_at = c.offset();
    const uint8_t op = c.u8("record opcode");
    ByteCursor r = c.sub(c.u64("record length"), "summary record");
    switch (static_cast<Opcode>(op)) {
      case Opcode::Schema: s.catalog.add(decode_schema(r), f.path(), rec_at); break;
      case Opcode::Channel: s.catalog.add(decode_channel(r), f.path(), rec_at); break;
      case Opcode::ChunkIndex: {
        ChunkIndex ci = decode_chunk_index(r);
        if (ci.chunk_start_offset < header_end || ci.chunk_length < kRecordPrefix ||
            ci.chunk_start_offset > s.data_end_offset ||
            ci.chunk_length > s.data_end_offset - ci.chunk_start_offset)
          fail(f, rec_at, "chunk index points outside the data section");
        if (ci.message_start_time > ci.message_end_time)
          fail(f, rec_at, "chunk index start time after its end time");
        s.chunks.push_back(std::move(ci));
        break;
      }
      case Opcode::Statistics:
        if (s.have_stats) fail(f, rec_at, "second statistics record");
        s.stats = decode_statistics(r);
        s.have_stats = true;
        break;
      case Opcode::Header: case Opcode::Footer: case Opcode::Message: case Opcode::Chunk:
      case Opcode::MessageIndex: case Opcode::Attachment: case Opcode::Metadata:
      case Opcode::DataEnd:
        fail(f, rec_at, "record opcode " + std::to_string(op) + " is not allowed in the summary");
      case Opcode::SummaryOffset: {
        const SummaryOffset so = decode_summary_offset(r);
        const uint64_t end = ft.summary_offset_start != 0 ? ft.summary_offset_start : footer_at;
        if (so.group_start < ft.summary_start || so.group_start > end ||
            so.group_length > end - so.group_start)
          fail(f, rec_at, "summary offset points outside the summary section");
        break;
      }
      default: break;  // attachment and metadata indexes, unknown records
    }
  }
  for (const auto& [id, ch] : s.catalog.channels)
    if (ch.schema_id != 0 && !s.catalog.schemas.count(ch.schema_id))
      fail(f, ft.summary_start, "channel " + std::to_string(id) + " names unknown schema " +
                                    std::to_string(ch.schema_id));
  return s;
}

}  // namespace gnc::mcap
