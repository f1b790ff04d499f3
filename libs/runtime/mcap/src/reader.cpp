#include "gnc/mcap/reader.hpp"

#include <algorithm>

#include "byte_cursor.hpp"
#include "gnc/mcap/crc32.hpp"
#include "gnc/mcap/error.hpp"
#include "reader_state.hpp"
#include "summary.hpp"
#include "record_codec.hpp"

namespace gnc::mcap {
namespace {

[[noreturn]] void fail(const InputFile& f, uint64_t offset, const std::string& what) {
  throw Error(f.path() + ": offset " + std::to_string(offset) + ": " + what);
}

// Statistics are optional in the specification: count the chunks' messages instead.
Statistics count_statistics(const InputFile& f, const Catalog& catalog, const std::vector<ChunkIndex>& chunks) {
  Catalog scratch = catalog;
  Statistics st;
  for (const ChunkIndex& ci : chunks) {
    for (const Message& m : read_chunk(f, ci.chunk_start_offset, ci.chunk_length, scratch)) {
      if (st.message_count == 0 || m.log_time < st.message_start_time) st.message_start_time = m.log_time;
      if (m.log_time > st.message_end_time) st.message_end_time = m.log_time;
      ++st.message_count;
      ++st.channel_message_counts[m.channel_id];
    }
  }
  st.chunk_count = static_cast<uint32_t>(chunks.size());
  st.schema_count = static_cast<uint16_t>(catalog.schemas.size());
  st.channel_count = static_cast<uint32_t>(catalog.channels.size());
  return st;
}

}  // namespace

Reader::Reader(const std::string& path) : s_(std::make_unique<State>(path)) { open(); }

Reader::Reader(std::string name, std::vector<uint8_t> bytes)
    : s_(std::make_unique<State>(std::move(name), std::move(bytes))) {
  open();
}

void Reader::open() {
  s_->header = read_header(s_->file, s_->header_end);
  s_->footer = read_footer(s_->file, s_->header_end);
  if (s_->footer.summary_start != 0) {
    s_->indexed = true;
    SummarySection sum = read_summary(s_->file, s_->header_end, s_->footer);
    s_->data_end_offset = sum.data_end_offset;
    s_->catalog = std::move(sum.catalog);
    s_->chunks = std::move(sum.chunks);
    s_->stats = sum.have_stats ? sum.stats : count_statistics(s_->file, s_->catalog, s_->chunks);
    return;
  }
  ScanResult scan = scan_data_section(s_->file);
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
  const ScanResult scan = scan_data_section(f);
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
