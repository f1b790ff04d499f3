// MCAP reader: validates the file's structure and CRCs and streams its messages in log-time order.
//
//   gnc::mcap::Reader r("run.mcap");          // magic, header, footer, summary (+ summary CRC)
//   for (const auto& [id, ch] : r.channels()) ...;
//   gnc::mcap::MessageStream s = r.messages();
//   gnc::mcap::Message m;
//   while (s.next(m)) ...;                     // chunk CRCs checked as chunks are read
//
// A file with a summary is read through its chunk indexes; one without (footer summary_start 0)
// is scanned record by record. A truncated, unfinished or corrupt file throws gnc::mcap::Error
// "FILE: offset N: what is wrong" (a file that was never closed names `gnc bag recover`).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gnc/mcap/records.hpp"

namespace gnc::mcap {

class Reader;

// Messages in log-time order (ties: file order). Holds a reference to its Reader.
class MessageStream {
 public:
  explicit MessageStream(const Reader& reader);
  ~MessageStream();
  MessageStream(MessageStream&&) noexcept;
  bool next(Message& out);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// What verify() read.
struct VerifyReport {
  uint64_t messages = 0;
  uint64_t chunks = 0;
  bool data_crc_checked = false;  // false when the data end record stores CRC 0
};

class Reader {
 public:
  explicit Reader(const std::string& path);
  // Reads a file held in memory; `name` stands for the path in error messages.
  Reader(std::string name, std::vector<uint8_t> bytes);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  const std::string& path() const;
  uint64_t file_size() const;
  const Header& header() const;
  bool indexed() const;  // true: read through the summary section
  const std::map<uint16_t, Schema>& schemas() const;
  const std::map<uint16_t, Channel>& channels() const;
  const Statistics& statistics() const;
  const std::vector<ChunkIndex>& chunk_indexes() const;

  MessageStream messages() const;
  // Reads the whole data section: data section CRC, every chunk and its CRC, and the summary's
  // counts against what the chunks hold. Throws Error on the first disagreement.
  VerifyReport verify() const;

  struct State;  // implementation detail (src/reader_state.hpp)

 private:
  friend class MessageStream;
  void open();
  std::unique_ptr<State> s_;
};

}  // namespace gnc::mcap
