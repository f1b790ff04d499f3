#include "gnc/mcap/recover.hpp"

#include <map>

#include "data_scanner.hpp"
#include "gnc/mcap/error.hpp"
#include "input_file.hpp"

namespace gnc::mcap {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

Compression compression_of(const std::string& name) {
  if (name == "lz4") return Compression::Lz4;
  if (name == "zstd") return Compression::Zstd;
  return Compression::None;
}

// Copies schemas and channels into the writer on first use, keeping a map of old to new ids.
class Remap {
 public:
  explicit Remap(Writer& w) : w_(w) {}
  uint16_t channel(uint16_t old_id, const Catalog& cat) {
    auto it = channels_.find(old_id);
    if (it != channels_.end()) return it->second;
    const Channel& ch = cat.channels.at(old_id);
    uint16_t schema = 0;
    if (ch.schema_id != 0) {
      auto sit = cat.schemas.find(ch.schema_id);
      if (sit != cat.schemas.end())
        schema = w_.add_schema(sit->second.name, sit->second.encoding, sit->second.data);
    }
    const uint16_t id = w_.add_channel(ch.topic, ch.message_encoding, schema, ch.metadata);
    channels_.emplace(old_id, id);
    return id;
  }

 private:
  Writer& w_;
  std::map<uint16_t, uint16_t> channels_;
};

}  // namespace

std::string default_recover_output(const std::string& input) {
  if (ends_with(input, ".mcap.tmp")) return input.substr(0, input.size() - 4);
  if (ends_with(input, ".mcap")) return input.substr(0, input.size() - 5) + ".recovered.mcap";
  return input + ".recovered.mcap";
}

namespace {

RecoverResult recover_from(const InputFile& in, const std::string& output) {
  // First pass: what survives (and its compression); second pass writes it.
  const ScanResult probe = scan_data_section(in, ScanMode::Lenient);
  WriterOptions opt;
  opt.compression =
      probe.chunks.empty() ? Compression::Zstd : compression_of(probe.chunks.front().compression);
  opt.profile = probe.header.profile;
  opt.temp_suffix = ".recovering";  // NAME.mcap.tmp may be the input
  Writer w;
  w.open(output, opt);
  Remap remap(w);
  RecoverResult res;
  const ScanResult scan =
      scan_data_section(in, ScanMode::Lenient, [&](const Message& m, const Catalog& cat) {
        w.write(remap.channel(m.channel_id, cat), m.sequence, m.log_time, m.publish_time,
                m.data.data(), m.data.size());
      });
  for (const auto& [id, ch] : scan.catalog.channels) remap.channel(id, scan.catalog);
  w.close();
  res.output = output;
  res.messages = scan.stats.message_count;
  res.chunks_kept = scan.chunks.size();
  res.chunks_dropped = scan.bad_chunks;
  res.stop_reason = scan.stop_reason;
  return res;
}

}  // namespace

RecoverResult recover(const std::string& input, const std::string& output) {
  if (input == output || input == output + ".recovering")
    throw Error(input + ": recover would overwrite its input; name another output");
  return recover_from(InputFile(input), output);
}

RecoverResult recover(const std::string& input_name, std::vector<uint8_t> input_bytes, const std::string& output) {
  return recover_from(InputFile(input_name, std::move(input_bytes)), output);
}

}  // namespace gnc::mcap
