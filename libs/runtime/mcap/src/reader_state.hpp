// The Reader's state, shared by reader.cpp and message_stream.cpp.
#pragma once

#include <utility>

#include "data_scanner.hpp"
#include "gnc/mcap/reader.hpp"
#include "input_file.hpp"

namespace gnc::mcap {

struct Reader::State {
  explicit State(const std::string& path) : file(path) {}
  State(std::string name, std::vector<uint8_t> bytes) : file(std::move(name), std::move(bytes)) {}
  InputFile file;
  Header header;
  uint64_t header_end = 0;
  bool indexed = false;
  Footer footer;
  uint64_t data_end_offset = 0;  // offset of the data end record (indexed files)
  Catalog catalog;
  Statistics stats;
  std::vector<ChunkIndex> chunks;
  std::vector<uint64_t> loose_messages;  // unindexed files: message records outside chunks
};

}  // namespace gnc::mcap
