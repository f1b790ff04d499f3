// Recovery of an MCAP file that was not closed (SIGKILL, power loss, full disk) or is damaged:
// keeps every record that checks out and writes it to a new, valid, indexed file.
//
// What is checked (docs/recording.md): chunks by their CRC, decompression and records; schema,
// channel and metadata records by the check record gnc-mcap writes after each of them
// (Opcode::RecordCrc), schemas and channels also against their copies inside good chunks and in
// a summary whose CRC verifies, and everything by the data section CRC when the file was closed.
// A record that fails a check is dropped (a schema or channel is replaced by its checked copy
// when there is one) and named in `dropped`; a record no check covers (e.g. from a writer that
// writes no check records) is kept and named in `unverified`. After a record that cannot be
// framed, reading resumes at the next record that proves itself.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gnc/mcap/writer.hpp"

namespace gnc::mcap {

struct RecoverResult {
  std::string output;
  uint64_t messages = 0;        // messages kept
  uint64_t chunks_kept = 0;     // input chunks whose messages were kept
  uint64_t chunks_dropped = 0;  // input chunks that failed a check
  uint64_t schemas = 0;         // records kept
  uint64_t channels = 0;
  uint64_t metadata = 0;
  std::vector<std::string> dropped;     // one line per record dropped or replaced, with its offset
  std::vector<std::string> unverified;  // kept although no check covers it
  std::string stop_reason;              // why reading ended before a data end record ("" if it did not)
};

// The default output name: NAME.mcap.tmp -> NAME.mcap, NAME.mcap -> NAME.recovered.mcap.
std::string default_recover_output(const std::string& input);

// Reads `input` leniently and writes `output` (through output + ".recovering", renamed when
// done) with the compression of the input's first kept chunk. Throws Error when `input` is not
// an MCAP file at all (bad magic or header), when output == input, or when writing fails.
RecoverResult recover(const std::string& input, const std::string& output);
// The same for a file held in memory (`name` stands for its path in messages).
RecoverResult recover(const std::string& name, std::vector<uint8_t> bytes, const std::string& output);

}  // namespace gnc::mcap
