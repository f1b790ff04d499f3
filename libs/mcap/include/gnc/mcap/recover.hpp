// Recovery of an MCAP file that was not closed (SIGKILL, power loss, full disk) or is damaged:
// keeps the schemas, channels and every complete chunk whose checks pass (CRC, decompression,
// records), in file order, and writes them to a new, valid, indexed file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gnc/mcap/writer.hpp"

namespace gnc::mcap {

struct RecoverResult {
  std::string output;
  uint64_t messages = 0;        // messages kept
  uint64_t chunks_kept = 0;
  uint64_t chunks_dropped = 0;  // complete chunks that failed a check
  std::string stop_reason;      // why reading stopped before a data end record ("" if it did not)
};

// The default output name: NAME.mcap.tmp -> NAME.mcap, NAME.mcap -> NAME.recovered.mcap.
std::string default_recover_output(const std::string& input);

// Reads `input` leniently and writes `output` (through output + ".tmp", renamed when done) with
// the compression of the input's first good chunk. Throws Error when `input` is not an MCAP file
// at all (bad magic or header), when output == input, or when writing fails.
RecoverResult recover(const std::string& input, const std::string& output);
// The same for the bytes of a file already in memory; `input_name` stands for it in messages.
RecoverResult recover(const std::string& input_name, std::vector<uint8_t> input_bytes, const std::string& output);

}  // namespace gnc::mcap
