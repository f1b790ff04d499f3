// Record-by-record reading of the data section, used where no summary can be trusted: the
// reader of an unindexed file, full verification, and recovery of an unfinished file.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "gnc/mcap/records.hpp"
#include "byte_cursor.hpp"
#include "input_file.hpp"
#include "record_codec.hpp"

namespace gnc::mcap {

struct Catalog {
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  // Adds a schema or channel; a second, different record with the same id is an error.
  void add(const Schema& s, const std::string& file, uint64_t offset);
  void add(const Channel& c, const std::string& file, uint64_t offset);
};

// Reads the chunk record at `offset` (its size must be `record_size` when that is non-zero),
// decompresses it, checks its CRC and returns its messages in record order. Schemas and
// channels inside the chunk are added to `catalog`; a message on an unknown channel is an error.
std::vector<Message> read_chunk(const InputFile& file, uint64_t offset, uint64_t record_size,
                                Catalog& catalog);

// The same for a chunk record's content at `offset` already in memory; fills `view` if given.
std::vector<Message> parse_chunk(const InputFile& file, uint64_t offset, ByteCursor& content,
                                 Catalog& catalog, ChunkView* view);

// Reads the magic and the header record; returns the header and sets `end` to its end offset.
Header read_header(const InputFile& file, uint64_t& end);

enum class ScanMode {
  Strict,   // any defect throws Error
  Lenient,  // keep what is intact: skip chunks that fail their checks, stop at broken framing
};

struct ScanResult {
  Header header;
  Catalog catalog;
  std::vector<ChunkIndex> chunks;       // one per good chunk (no message index offsets)
  std::vector<uint64_t> loose_messages;  // offsets of message records outside chunks
  Statistics stats;                      // counted from the good chunks and loose messages
  bool data_end_found = false;
  uint64_t data_end_offset = 0;  // where the scan stopped when no data end was found
  uint32_t data_crc_stored = 0;
  uint32_t data_crc_computed = 0;
  uint64_t bad_chunks = 0;   // Lenient: chunks dropped for a failed check
  std::string stop_reason;   // Lenient: why the scan ended early ("" when it reached the end)
};

// Scans from the header to the data end record (or footer, or the end of the file).
// `on_message` (optional) receives every message of every good chunk and every loose message in
// file order, with the schemas and channels known at that point.
using MessageSink = std::function<void(const Message&, const Catalog&)>;
ScanResult scan_data_section(const InputFile& file, ScanMode mode,
                             const MessageSink& on_message = {});

}  // namespace gnc::mcap
