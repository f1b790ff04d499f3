// MCAP metadata records (opcode 0x0C): named string maps stored in the data section, listed by
// metadata index records (0x0D) in the summary. The recorder stores the resolved scenario of a
// run this way (docs/recording.md). Writing: Writer::add_metadata.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace gnc::mcap {

struct Metadata {
  std::string name;
  std::map<std::string, std::string> metadata;
};

// Every metadata record of the file's data section, in file order (a record-by-record scan from
// the header to the data end record, so it works on indexed and unindexed files alike). Throws
// Error naming the file and offset on a truncated or malformed record.
std::vector<Metadata> read_metadata(const std::string& path);
// The same for the bytes of a file already in memory; `name` stands for the file in messages.
std::vector<Metadata> read_metadata(const std::string& name, std::vector<uint8_t> bytes);

}  // namespace gnc::mcap
