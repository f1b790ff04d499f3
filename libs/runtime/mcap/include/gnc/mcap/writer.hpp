// MCAP writer: chunked, indexed files with a summary section (docs/recording.md).
//
//   gnc::mcap::Writer w;
//   w.open("run.mcap", {gnc::mcap::Compression::Zstd});      // writes run.mcap.tmp
//   uint16_t s = w.add_schema("gnc::msg::Tick", "omgidl", idl_text);
//   uint16_t c = w.add_channel("/gnc/tick", "cdr", s, {{"offered_qos_profiles", qos}});
//   w.write(c, seq, log_ns, publish_ns, cdr_bytes.data(), cdr_bytes.size());
//   w.close();                                                // summary, fsync, rename
//
// Every failed write (ENOSPC, EIO, EACCES ...) throws gnc::mcap::Error at once, naming the path
// and the errno text; the writer is unusable afterwards. An unknown schema or channel id throws
// std::invalid_argument and leaves the writer usable. Not thread-safe: one thread makes all
// calls. The destructor does not finalise: an unclosed file stays NAME.mcap.tmp, which
// `gnc bag recover` turns into a valid file (everything up to the last written chunk).
//
// Crash safety: a chunk is written when it reaches any of ChunkLimits (bytes, messages, age), so
// a killed writer loses at most that much; the age limit needs write() or flush_due() calls (a
// recorder calls flush_due() from its loop). Schemas, channels and metadata are written at once,
// each followed by a check record (its CRC-32, opcode Opcode::RecordCrc), and every schema and
// channel is repeated in the next chunk (CRC-checked), so `recover` can verify each of them.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gnc/mcap/records.hpp"

namespace gnc::mcap {

// What closes the open chunk (whichever comes first); 0 switches a limit off (bytes: 1).
struct ChunkLimits {
  uint64_t bytes = 1u << 20;  // uncompressed records
  uint64_t messages = 10000;  // message records
  double seconds = 1.0;       // age of the chunk's first record (checked by write and flush_due)
};

struct WriterOptions {
  Compression compression = Compression::Zstd;
  int compression_level = 0;  // 0: codec default (zstd 1, lz4 fast)
  ChunkLimits chunk;
  std::string profile;             // Header profile ("" for generic DDS/CDR recordings)
  std::string library = "gnc-mcap 0.2";
  // Bytes go to path + temp_suffix until close() renames the file.
  std::string temp_suffix = ".tmp";
  // Write to `path` itself, with no temporary name and no rename (for devices and pipes).
  bool write_in_place = false;
};

class Writer {
 public:
  Writer();
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Creates path + temp_suffix and writes the magic and the header.
  void open(const std::string& path, const WriterOptions& options = {});
  // Returns the schema id (1, 2, ...); the same name, encoding and data give the same id.
  uint16_t add_schema(const std::string& name, const std::string& encoding,
                      const std::vector<uint8_t>& data);
  uint16_t add_schema(const std::string& name, const std::string& encoding,
                      const std::string& data);
  // Returns the channel id (1, 2, ...). schema_id 0 means "no schema".
  uint16_t add_channel(const std::string& topic, const std::string& message_encoding,
                       uint16_t schema_id, const std::map<std::string, std::string>& metadata = {});
  void write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
             uint64_t publish_time_ns, const uint8_t* data, size_t size);
  // Writes a metadata record (name and string map) now, outside any chunk; the summary lists
  // it in a metadata index and the statistics count it (gnc/mcap/metadata.hpp reads it back).
  void add_metadata(const std::string& name, const std::map<std::string, std::string>& metadata);
  // Writes the open chunk and its message indexes now (bounds what a SIGKILL loses).
  void flush_chunk();
  // Writes the open chunk if it is older than ChunkLimits::seconds; returns true if it did.
  bool flush_due();
  // Last chunk, data end (data section CRC), summary, summary offsets, footer (summary CRC),
  // magic; fsync; rename NAME.mcap.tmp -> NAME.mcap.
  void close();

  bool is_open() const;
  const std::string& path() const;       // the final name
  const std::string& temp_path() const;  // where bytes go until close()
  uint64_t message_count() const;
  uint64_t bytes_written() const;        // file bytes so far (open chunk not included)
  uint64_t chunk_count() const;          // chunks written so far

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace gnc::mcap
