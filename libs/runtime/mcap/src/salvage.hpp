// The lenient scan behind `gnc bag recover`: reads a damaged or unfinished file record by record
// and checks every record it can: chunk CRCs, the check records (Opcode::RecordCrc) after
// schemas, channels and metadata, the copies of schemas and channels inside good chunks and in a
// summary whose CRC verifies, and the data section CRC. After a record that cannot be framed or
// fails its check, reading resumes at the next record that proves itself (a chunk whose CRC
// checks, or a record whose check record agrees), searched from the end of the last record that
// did; what was read in between, unproven, is not kept.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gnc/mcap/metadata.hpp"
#include "gnc/mcap/records.hpp"
#include "input_file.hpp"

namespace gnc::mcap {

// What a schema, channel or metadata record's check record said.
enum class Check { None, Passed, Failed };

template <class R>
struct Found {
  R record;
  uint64_t offset = 0;
  Check check = Check::None;
};

// A checked copy of a schema or channel (inside a good chunk or a verified summary).
template <class R>
struct Copy {
  R record;
  std::string where;  // "the chunk at offset 4711", "the summary"
};

// A chunk or a message outside chunks whose messages recovery keeps, in file order.
struct KeptUnit {
  uint64_t offset = 0;
  uint64_t length = 0;  // whole record
  bool chunk = true;
  std::string compression;  // chunks
};

struct SalvageScan {
  Header header;
  std::vector<Found<Schema>> schemas;    // records outside chunks, in file order
  std::vector<Found<Channel>> channels;
  std::vector<Found<Metadata>> metadata;
  std::map<uint16_t, Copy<Schema>> checked_schemas;  // first checked copy of each id
  std::map<uint16_t, Copy<Channel>> checked_channels;
  std::vector<KeptUnit> units;
  uint64_t chunks_dropped = 0;
  bool data_crc_verified = false;        // a gap-free scan matched the data end's CRC
  std::vector<std::string> dropped;      // what was dropped, one line each with its offset
  std::vector<std::string> unverified;   // chunks and messages kept without any check
  std::string stop_reason;               // why reading ended before a data end record
};

// Throws Error only when the input is not an MCAP file (bad magic or header).
SalvageScan salvage_scan(const InputFile& f);

}  // namespace gnc::mcap
