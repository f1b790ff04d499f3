#include "gnc/mcap/reader.hpp"

#include <algorithm>

#include "byte_cursor.hpp"
#include "gnc/mcap/crc32.hpp"
#include "gnc/mcap/error.hpp"
#include "reader_state.hpp"
#include "record_codec.hpp"

namespace gnc::mcap {
namespace {

[[noreturn]] void fail(const InputFile& f, uint64_t offset, const std::string& what) {
  throw Error(f.path() + ": offset " + std::to_string(offset) + ": " + what);
}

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

void read_summary(Reader::State& s) {
  const InputFile& f = s.file;
  const uint64_t footer_at = f.size() - kFooterRecordSize - sizeof kMagic;
  const Footer& ft = s.footer;
  if (ft.summary_start < s.header_end + kDataEndRecordSize || ft.summary_start > footer_at)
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
  bool have_stats = false;
  while (!c.empty()) {
    const uint64_t rec_at = c.offset();
    const uint8_t op = c.u8("record opcode");
    ByteCursor r = c.sub(c.u64("record length"), "summary record");
    switch (static_cast<Opcode>(op)) {
      case Opcode::Schema: s.catalog.add(decode_schema(r), f.path(), rec_at); break;
      case Opcode::Channel: s.catalog.add(decode_channel(r), f.path(), rec_at); break;
      case Opcode::ChunkIndex: {
        ChunkIndex ci = decode_chunk_index(r);
        if (ci.chunk_start_offset < s.header_end || ci.chunk_length < kRecordPrefix ||
            ci.chunk_start_offset > s.data_end_offset ||
            ci.chunk_length > s.data_end_offset - ci.chunk_start_offset)
          fail(f, rec_at, "chunk index points outside the data section");
        if (ci.message_start_time > ci.message_end_time)
          fail(f, rec_at, "chunk index start time after its end time");
        s.chunks.push_back(std::move(ci));
        break;
      }
      case Opcode::Statistics:
        if (have_stats) fail(f, rec_at, "second statistics record");
        s.stats = decode_statistics(r);
        have_stats = true;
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
  if (!have_stats) {  // optional in the specification: count the chunks' messages
    Catalog scratch = s.catalog;
    s.stats = Statistics{};
    for (const ChunkIndex& ci : s.chunks) {
      for (const Message& m : read_chunk(f, ci.chunk_start_offset, ci.chunk_length, scratch)) {
        if (s.stats.message_count == 0 || m.log_time < s.stats.message_start_time)
          s.stats.message_start_time = m.log_time;
        if (m.log_time > s.stats.message_end_time) s.stats.message_end_time = m.log_time;
        ++s.stats.message_count;
        ++s.stats.channel_message_counts[m.channel_id];
      }
    }
    s.stats.chunk_count = static_cast<uint32_t>(s.chunks.size());
    s.stats.schema_count = static_cast<uint16_t>(s.catalog.schemas.size());
    s.stats.channel_count = static_cast<uint32_t>(s.catalog.channels.size());
  }
}

}  // namespace

Reader::Reader(const std::string& path) : s_(std::make_unique<State>(path)) { open(); }

Reader::Reader(const std::string& name, std::vector<uint8_t> bytes)
    : s_(std::make_unique<State>(name, std::move(bytes))) {
  open();
}

void Reader::open() {
  s_->header = read_header(s_->file, s_->header_end);
  s_->footer = read_footer(s_->file, s_->header_end);
  if (s_->footer.summary_start != 0) {
    s_->indexed = true;
    read_summary(*s_);
    return;
  }
  ScanResult scan = scan_data_section(s_->file, ScanMode::Strict);
  s_->catalog = std::move(scan.catalog);
  s_->stats = scan.stats;
  s_->chunks = std::move(scan.chunks);
  s_->loose_messages = std::move(scan.loose_messages);
  s_->data_end_offset = scan.data_end_offset;
}

Reader::~Reader() = default;

const std::string& Reader::path() const { return s_->file.path(); }
uint64_t Reader::file_size() const { return s_->file.size(); }
const Header& Reader::header() const { return s_->header; }
bool Reader::indexed() const { return s_->indexed; }
const std::map<uint16_t, Schema>& Reader::schemas() const { return s_->catalog.schemas; }
const std::map<uint16_t, Channel>& Reader::channels() const { return s_->catalog.channels; }
const Statistics& Reader::statistics() const { return s_->stats; }
const std::vector<ChunkIndex>& Reader::chunk_indexes() const { return s_->chunks; }
MessageStream Reader::messages() const { return MessageStream(*this); }

VerifyReport Reader::verify() const {
  const InputFile& f = s_->file;
  const ScanResult scan = scan_data_section(f, ScanMode::Strict);
  if (scan.data_crc_stored != 0 && scan.data_crc_stored != scan.data_crc_computed)
    fail(f, scan.data_end_offset, "data section CRC mismatch (stored " +
                                      std::to_string(scan.data_crc_stored) + ", computed " +
                                      std::to_string(scan.data_crc_computed) + ")");
  if (s_->indexed) {
    if (!scan.data_end_found || scan.data_end_offset != s_->data_end_offset)
      fail(f, scan.data_end_offset, "data section does not end where the footer says");
    const Statistics& a = s_->stats;
    const Statistics& b = scan.stats;
    if (a.message_count != b.message_count || a.chunk_count != b.chunk_count ||
        a.channel_message_counts.size() < b.channel_message_counts.size())
      fail(f, s_->footer.summary_start,
           "statistics say " + std::to_string(a.message_count) + " messages in " +
               std::to_string(a.chunk_count) + " chunks, the data section holds " +
               std::to_string(b.message_count) + " in " + std::to_string(b.chunk_count));
    for (const auto& [ch, n] : b.channel_message_counts) {
      auto it = a.channel_message_counts.find(ch);
      if (it == a.channel_message_counts.end() || it->second != n)
        fail(f, s_->footer.summary_start,
             "statistics disagree with the data section on channel " + std::to_string(ch));
    }
    if (scan.chunks.size() != s_->chunks.size())
      fail(f, s_->footer.summary_start, "chunk indexes disagree with the data section");
    std::vector<ChunkIndex> listed = s_->chunks;  // the summary need not list them in file order
    std::sort(listed.begin(), listed.end(), [](const ChunkIndex& a, const ChunkIndex& b) {
      return a.chunk_start_offset < b.chunk_start_offset;
    });
    for (size_t i = 0; i < scan.chunks.size(); ++i)
      if (scan.chunks[i].chunk_start_offset != listed[i].chunk_start_offset ||
          scan.chunks[i].chunk_length != listed[i].chunk_length ||
          scan.chunks[i].message_start_time != listed[i].message_start_time ||
          scan.chunks[i].message_end_time != listed[i].message_end_time)
        fail(f, scan.chunks[i].chunk_start_offset, "chunk index disagrees with the chunk");
  }
  return {scan.stats.message_count, scan.stats.chunk_count, scan.data_crc_stored != 0};
}

}  // namespace gnc::mcap
