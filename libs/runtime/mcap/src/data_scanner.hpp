// Record-by-record reading of the data section, used where no summary can be trusted: the
// reader of an unindexed file and full verification (any defect throws Error). Recovery has its
// own, lenient scan (salvage.hpp) built on the same pieces.
#pragma once

#include <cstdint>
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

struct RecordPrefix {
  uint8_t opcode = 0;
  uint64_t length = 0;
};
// Reads a record's opcode and length at `offset`; throws Error when the record runs past the end.
RecordPrefix read_prefix(const InputFile& f, uint64_t offset, const char* what);

// Reads the chunk record at `offset` (its size must be `record_size` when that is non-zero),
// decompresses it, checks its CRC and returns its messages in record order. Schemas and
// channels inside the chunk are added to `catalog`; a message on an unknown channel is an error.
std::vector<Message> read_chunk(const InputFile& file, uint64_t offset, uint64_t record_size,
                                Catalog& catalog);

// The same for a chunk record's content at `offset` already in memory; fills `view` if given.
// With require_channels false a message's channel need not be known (recovery resolves it).
std::vector<Message> parse_chunk(const InputFile& file, uint64_t offset, ByteCursor& content,
                                 Catalog& catalog, ChunkView* view, bool require_channels = true);

// Reads the magic and the header record; returns the header and sets `end` to its end offset.
Header read_header(const InputFile& file, uint64_t& end);

// Continues `crc` over a whole record: its prefix, then its content (0: the record's own CRC).
uint32_t crc_update_record(uint32_t crc, const RecordPrefix& p, const std::vector<uint8_t>& content);

struct ScanResult {
  Header header;
  Catalog catalog;
  std::vector<ChunkIndex> chunks;       // one per chunk (no message index offsets)
  std::vector<uint64_t> loose_messages;  // offsets of message records outside chunks
  Statistics stats;                      // counted from the chunks and loose messages
  bool data_end_found = false;
  uint64_t data_end_offset = 0;  // where the scan stopped when no data end was found
  uint32_t data_crc_stored = 0;
  uint32_t data_crc_computed = 0;
};

// Scans from the header to the data end record (or footer); any defect throws Error: a record
// running past the end, a bad chunk, a schema, channel or metadata record whose check record
// (Opcode::RecordCrc) disagrees with it, a message on an unknown channel.
ScanResult scan_data_section(const InputFile& file);

}  // namespace gnc::mcap
