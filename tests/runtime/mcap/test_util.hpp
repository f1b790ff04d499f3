// Helpers for the gnc_mcap tests: temporary folders, sample recordings, raw file bytes, messages read.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/records.hpp"
#include "gnc/mcap/writer.hpp"

namespace gnc::mcap::test {

// A fresh folder under the system temp dir, removed at the end of the scope.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "gnc_mcap_XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline std::vector<uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

inline void write_bytes(const std::string& path, const std::vector<uint8_t>& b) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

// Every message of the file in the reader's (log-time) order.
inline std::vector<Message> read_all(const Reader& r) {
  std::vector<Message> out;
  MessageStream s = r.messages();
  Message m;
  while (s.next(m)) out.push_back(m);
  return out;
}

// What a sample recording holds, to compare a reader's view against.
struct Sample {
  std::vector<Message> messages;  // in write order
  std::vector<std::string> topics;
};

inline const char* kIdl = "module gnc { module msg { struct Tick { unsigned long tick; }; }; };";

// `channels` topics /t0 .. /tN with CDR payloads of 40..240 bytes from a seeded generator. Log
// times rise by 1 ms a message, with some jitter between channels, so chunks overlap in time.
inline Sample write_sample(Writer& w, int channels, int messages, uint64_t seed = 1) {
  Sample s;
  const uint16_t schema = w.add_schema("gnc::msg::Tick", "omgidl", std::string(kIdl));
  std::vector<uint16_t> ids;
  for (int c = 0; c < channels; ++c) {
    s.topics.push_back("/t" + std::to_string(c));
    ids.push_back(w.add_channel(s.topics.back(), "cdr", schema,
                                {{"qos", "reliability: reliable\ndurability: volatile\n"}}));
  }
  std::mt19937_64 rng(seed);
  std::vector<uint32_t> seq(channels, 0);
  for (int i = 0; i < messages; ++i) {
    const int c = static_cast<int>(rng() % static_cast<uint64_t>(channels));
    Message m;
    m.channel_id = ids[c];
    m.sequence = ++seq[c];
    m.log_time = 1765540800000000000ull + uint64_t(i) * 1000000u + rng() % 3000000u;
    m.publish_time = m.log_time - 1000u;
    m.data.resize(40 + rng() % 201);
    m.data[0] = 0x00;
    m.data[1] = 0x01;  // CDR little-endian encapsulation header
    for (size_t k = 4; k < m.data.size(); ++k) m.data[k] = static_cast<uint8_t>(rng() % 7);
    w.write(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data.data(), m.data.size());
    s.messages.push_back(std::move(m));
  }
  return s;
}

}  // namespace gnc::mcap::test
