#include "gnc/mcap/writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "byte_buffer.hpp"
#include "gnc/mcap/compression.hpp"
#include "gnc/mcap/crc32.hpp"
#include "gnc/mcap/error.hpp"
#include "gnc/mcap/metadata.hpp"
#include "metadata_codec.hpp"
#include "output_file.hpp"
#include "record_codec.hpp"

namespace gnc::mcap {

struct Writer::State {
  WriterOptions options;
  std::string path;
  std::string temp_path;
  OutputFile file;
  bool failed = false;
  std::string failure;
  uint32_t data_crc = 0;  // running CRC of every byte from offset 0 to the data end record

  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  Statistics stats;
  std::vector<ChunkIndex> chunk_indexes;
  struct MetadataEntry {
    uint64_t offset, length;
    std::string name;
  };
  std::vector<MetadataEntry> metadata_index;

  ByteBuffer chunk;  // uncompressed records of the open chunk
  uint64_t chunk_start = 0;
  uint64_t chunk_end = 0;
  uint64_t chunk_messages = 0;
  std::chrono::steady_clock::time_point chunk_opened;  // when its first record came
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_entries;

  ByteBuffer scratch;

  // Appends bytes to the data section.
  void emit(const uint8_t* p, size_t n) {
    data_crc = crc32_update(data_crc, p, n);
    file.write(p, n);
  }
  void emit(ByteBuffer& b) {
    emit(b.bytes.data(), b.size());
    b.clear();
  }
  // A schema, channel or metadata record (alone in b) with its check record after it.
  void emit_checked(ByteBuffer& b) {
    encode_record_crc(b, crc32(b.bytes.data(), b.size()));
    emit(b);
  }
  // Appends a record to the open chunk (starting its age when it is the first).
  void to_chunk(const uint8_t* p, size_t n) {
    if (chunk.size() == 0) chunk_opened = std::chrono::steady_clock::now();
    chunk.raw(p, n);
  }
  bool chunk_due() const {
    const ChunkLimits& l = options.chunk;
    if (chunk.size() == 0) return false;
    if (chunk.size() >= l.bytes || (l.messages > 0 && chunk_messages >= l.messages)) return true;
    return l.seconds > 0 &&
           std::chrono::steady_clock::now() - chunk_opened >= std::chrono::duration<double>(l.seconds);
  }
  // Runs `f`; an error marks the writer failed, so every later call reports it at once.
  template <class F>
  auto guarded(F&& f) {
    if (failed) throw Error(temp_path + ": writer unusable after an earlier error: " + failure);
    if (!file.is_open()) throw Error(temp_path + ": writer is not open");
    try {
      return f();
    } catch (const Error& e) {
      failed = true;
      failure = e.what();
      throw;
    }
  }
};

namespace {

void sync_directory_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the rename itself already succeeded
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

Writer::Writer() = default;
Writer::~Writer() = default;

bool Writer::is_open() const { return s_ && s_->file.is_open(); }
const std::string& Writer::path() const { return s_->path; }
const std::string& Writer::temp_path() const { return s_->temp_path; }
uint64_t Writer::message_count() const { return s_ ? s_->stats.message_count : 0; }
uint64_t Writer::bytes_written() const { return s_ ? s_->file.offset() : 0; }
uint64_t Writer::chunk_count() const { return s_ ? s_->stats.chunk_count : 0; }

void Writer::open(const std::string& path, const WriterOptions& options) {
  if (is_open()) throw Error(s_->temp_path + ": writer is already open");
  s_ = std::make_unique<State>();
  s_->options = options;
  if (s_->options.chunk.bytes == 0) s_->options.chunk.bytes = 1;
  s_->path = path;
  s_->temp_path = options.write_in_place ? path : path + options.temp_suffix;
  s_->file.open(s_->temp_path);
  s_->guarded([&] {
    s_->scratch.raw(kMagic, sizeof kMagic);
    encode(s_->scratch, Header{options.profile, options.library});
    s_->emit(s_->scratch);
  });
}

uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                            const std::vector<uint8_t>& data) {
  if (!s_) throw Error("writer is not open");
  return s_->guarded([&] {
    for (const Schema& x : s_->schemas)
      if (x.name == name && x.encoding == encoding && x.data == data) return x.id;
    if (s_->schemas.size() >= 0xFFFE) throw Error(s_->temp_path + ": too many schemas");
    Schema sc{static_cast<uint16_t>(s_->schemas.size() + 1), name, encoding, data};
    encode(s_->scratch, sc);
    s_->to_chunk(s_->scratch.bytes.data(), s_->scratch.size());
    s_->emit_checked(s_->scratch);
    s_->schemas.push_back(std::move(sc));
    return s_->schemas.back().id;
  });
}

uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                            const std::string& data) {
  return add_schema(name, encoding, std::vector<uint8_t>(data.begin(), data.end()));
}

uint16_t Writer::add_channel(const std::string& topic, const std::string& message_encoding,
                             uint16_t schema_id,
                             const std::map<std::string, std::string>& metadata) {
  if (!s_) throw Error("writer is not open");
  return s_->guarded([&] {
    if (schema_id > s_->schemas.size())
      throw std::invalid_argument(s_->temp_path + ": channel '" + topic +
                                  "' names unknown schema id " + std::to_string(schema_id));
    if (s_->channels.size() >= 0xFFFE) throw Error(s_->temp_path + ": too many channels");
    Channel ch{static_cast<uint16_t>(s_->channels.size() + 1), schema_id, topic,
               message_encoding, metadata};
    encode(s_->scratch, ch);
    s_->to_chunk(s_->scratch.bytes.data(), s_->scratch.size());
    s_->emit_checked(s_->scratch);
    s_->stats.channel_message_counts[ch.id] = 0;
    s_->channels.push_back(std::move(ch));
    return s_->channels.back().id;
  });
}

void Writer::write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
                   uint64_t publish_time_ns, const uint8_t* data, size_t size) {
  if (!s_) throw Error("writer is not open");
  s_->guarded([&] {
    State& s = *s_;
    if (channel_id == 0 || channel_id > s.channels.size())
      throw std::invalid_argument(s.temp_path + ": write to unknown channel id " +
                                  std::to_string(channel_id));
    if (s.chunk_messages == 0) {
      s.chunk_start = log_time_ns;
      s.chunk_end = log_time_ns;
    }
    if (s.chunk.size() == 0) s.chunk_opened = std::chrono::steady_clock::now();
    s.chunk_entries[channel_id].emplace_back(log_time_ns, s.chunk.size());
    encode_message(s.chunk, channel_id, sequence, log_time_ns, publish_time_ns, data, size);
    ++s.chunk_messages;
    if (log_time_ns < s.chunk_start) s.chunk_start = log_time_ns;
    if (log_time_ns > s.chunk_end) s.chunk_end = log_time_ns;
    Statistics& st = s.stats;
    if (st.message_count == 0 || log_time_ns < st.message_start_time)
      st.message_start_time = log_time_ns;
    if (st.message_count == 0 || log_time_ns > st.message_end_time)
      st.message_end_time = log_time_ns;
    ++st.message_count;
    ++st.channel_message_counts[channel_id];
    if (s.chunk_due()) flush_chunk();
  });
}

bool Writer::flush_due() {
  if (!s_) throw Error("writer is not open");
  if (!s_->chunk_due()) return false;
  flush_chunk();
  return true;
}

void Writer::add_metadata(const std::string& name, const std::map<std::string, std::string>& metadata) {
  if (!s_) throw Error("writer is not open");
  s_->guarded([&] {
    State& s = *s_;
    const uint64_t at = s.file.offset();
    encode(s.scratch, Metadata{name, metadata});
    const uint64_t length = s.scratch.size();
    s.emit_checked(s.scratch);
    s.metadata_index.push_back({at, length, name});
    ++s.stats.metadata_count;
  });
}

void Writer::flush_chunk() {
  if (!s_) throw Error("writer is not open");
  s_->guarded([&] {
    State& s = *s_;
    if (s.chunk.size() == 0) return;
    const std::vector<uint8_t>& raw = s.chunk.bytes;
    const std::vector<uint8_t> packed =
        compress(s.options.compression, s.options.compression_level, raw.data(), raw.size());
    ChunkIndex ci;
    // Zero times for a chunk of schemas and channels only, as the specification says.
    ci.message_start_time = s.chunk_messages ? s.chunk_start : 0;
    ci.message_end_time = s.chunk_messages ? s.chunk_end : 0;
    ci.chunk_start_offset = s.file.offset();
    ci.compression = compression_name(s.options.compression);
    ci.compressed_size = packed.size();
    ci.uncompressed_size = raw.size();
    // Chunk record: times, sizes, CRC of the uncompressed records, compression, records.
    ByteBuffer& h = s.scratch;
    h.u8(static_cast<uint8_t>(Opcode::Chunk));
    h.u64(8 + 8 + 8 + 4 + 4 + ci.compression.size() + 8 + packed.size());
    h.u64(ci.message_start_time);
    h.u64(ci.message_end_time);
    h.u64(ci.uncompressed_size);
    h.u32(crc32(raw.data(), raw.size()));
    h.str(ci.compression);
    h.u64(packed.size());
    ci.chunk_length = h.size() + packed.size();
    s.emit(h);
    s.emit(packed.data(), packed.size());
    // One message index per channel present in the chunk, in channel order.
    const uint64_t index_start = s.file.offset();
    for (auto& [channel, entries] : s.chunk_entries) {
      // Entries by log time (offsets break ties), as indexed readers expect.
      std::sort(entries.begin(), entries.end());
      ci.message_index_offsets[channel] = index_start + h.size();
      encode_message_index(h, channel, entries);
    }
    ci.message_index_length = h.size();
    s.emit(h);
    s.chunk_indexes.push_back(std::move(ci));
    ++s.stats.chunk_count;
    s.chunk.clear();
    s.chunk_entries.clear();
    s.chunk_messages = 0;
  });
}

void Writer::close() {
  if (!s_) throw Error("writer is not open");
  flush_chunk();
  s_->guarded([&] {
    State& s = *s_;
    encode_data_end(s.scratch, s.data_crc);
    s.file.write(s.scratch.bytes.data(), s.scratch.size());
    s.scratch.clear();

    // Summary: one group per record kind, each listed in the summary offset section.
    const uint64_t summary_start = s.file.offset();
    ByteBuffer sum;
    std::vector<SummaryOffset> groups;
    auto group = [&](Opcode op, auto&& body) {
      const size_t at = sum.size();
      body();
      if (sum.size() > at)
        groups.push_back({static_cast<uint8_t>(op), summary_start + at, sum.size() - at});
    };
    group(Opcode::Schema, [&] { for (const Schema& x : s.schemas) encode(sum, x); });
    group(Opcode::Channel, [&] { for (const Channel& x : s.channels) encode(sum, x); });
    s.stats.schema_count = static_cast<uint16_t>(s.schemas.size());
    s.stats.channel_count = static_cast<uint32_t>(s.channels.size());
    group(Opcode::Statistics, [&] { encode(sum, s.stats); });
    group(Opcode::ChunkIndex, [&] { for (const ChunkIndex& x : s.chunk_indexes) encode(sum, x); });
    group(Opcode::MetadataIndex, [&] {
      for (const State::MetadataEntry& m : s.metadata_index) encode_metadata_index(sum, m.offset, m.length, m.name);
    });
    const uint64_t summary_offset_start = summary_start + sum.size();
    for (const SummaryOffset& g : groups) encode(sum, g);
    // Footer; its CRC covers the summary, the summary offsets and the footer up to the CRC.
    const size_t footer_at = sum.size();
    encode(sum, Footer{summary_start, summary_offset_start, 0});
    const uint32_t crc = crc32(sum.bytes.data(), sum.size() - 4);
    sum.patch_u32(footer_at + kFooterRecordSize - 4, crc);
    sum.raw(kMagic, sizeof kMagic);
    s.file.write(sum.bytes.data(), sum.size());
    s.file.sync();
    s.file.close();
    if (s.temp_path != s.path) {
      if (std::rename(s.temp_path.c_str(), s.path.c_str()) != 0)
        throw Error(s.temp_path + ": cannot rename to " + s.path + ": " + std::strerror(errno));
      sync_directory_of(s.path);
    }
  });
}

}  // namespace gnc::mcap
