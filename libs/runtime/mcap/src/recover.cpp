#include "gnc/mcap/recover.hpp"

#include <map>

#include "byte_cursor.hpp"
#include "data_scanner.hpp"
#include "gnc/mcap/error.hpp"
#include "input_file.hpp"
#include "salvage.hpp"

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

std::string at(uint64_t offset) { return "offset " + std::to_string(offset) + ": "; }

bool same(const Schema& a, const Schema& b) {
  return a.id == b.id && a.name == b.name && a.encoding == b.encoding && a.data == b.data;
}
bool same(const Channel& a, const Channel& b) {
  return a.id == b.id && a.schema_id == b.schema_id && a.topic == b.topic &&
         a.message_encoding == b.message_encoding && a.metadata == b.metadata;
}

// The schemas or channels that recovery keeps: per id, the checked copy (chunk or summary) if
// there is one, else the first record outside chunks that did not fail its check. Every record
// that failed or disagrees with the kept one is named in `dropped`.
template <class R>
std::map<uint16_t, R> resolve(const std::vector<Found<R>>& found, const std::map<uint16_t, Copy<R>>& checked,
                              bool data_crc_verified, const char* kind, RecoverResult& out) {
  std::map<uint16_t, R> kept;
  std::map<uint16_t, std::string> source;
  for (const auto& [id, c] : checked) {
    kept.emplace(id, c.record);
    source.emplace(id, c.where);
  }
  const std::string what = kind;
  for (const Found<R>& f : found) {
    const uint16_t id = f.record.id;
    const std::string name = what + " " + std::to_string(id);
    auto k = kept.find(id);
    if (f.check == Check::Failed) {
      out.dropped.push_back(at(f.offset) + name + " fails its check record's CRC: " +
                            (k != kept.end() ? "its checked copy in " + source[id] + " is kept" : "dropped"));
    } else if (k != kept.end()) {
      if (!same(k->second, f.record))
        out.dropped.push_back(at(f.offset) + name + " differs from its checked copy in " + source[id] +
                              ": the copy is kept");
    } else {
      kept.emplace(id, f.record);
      source.emplace(id, "the record at offset " + std::to_string(f.offset));
      if (f.check != Check::Passed && !data_crc_verified)
        out.unverified.push_back(at(f.offset) + name + " (no check record, no checked copy)");
    }
  }
  return kept;
}

// Copies the kept schemas and channels into the writer (in id order) and maps old to new ids.
class Remap {
 public:
  Remap(Writer& w, const std::map<uint16_t, Schema>& schemas, std::map<uint16_t, Channel> channels,
        RecoverResult& out) {
    std::map<uint16_t, uint16_t> schema_ids;
    for (const auto& [id, s] : schemas) schema_ids[id] = w.add_schema(s.name, s.encoding, s.data);
    for (auto& [id, ch] : channels) {
      auto s = schema_ids.find(ch.schema_id);
      if (ch.schema_id != 0 && s == schema_ids.end())
        out.dropped.push_back("channel " + std::to_string(id) + " (" + ch.topic + ") names schema " +
                              std::to_string(ch.schema_id) + ", which is not kept: the channel is kept without a schema");
      channels_[id] = w.add_channel(ch.topic, ch.message_encoding, s == schema_ids.end() ? 0 : s->second, ch.metadata);
    }
    out.schemas = schema_ids.size();
    out.channels = channels_.size();
  }
  // 0 when the channel is not kept.
  uint16_t channel(uint16_t old_id) const {
    auto it = channels_.find(old_id);
    return it == channels_.end() ? 0 : it->second;
  }

 private:
  std::map<uint16_t, uint16_t> channels_;
};

RecoverResult recover_from(const InputFile& in, const std::string& output) {
  SalvageScan scan = salvage_scan(in);
  RecoverResult res;
  res.output = output;
  res.dropped = std::move(scan.dropped);
  res.unverified = std::move(scan.unverified);
  res.stop_reason = scan.stop_reason;
  res.chunks_dropped = scan.chunks_dropped;
  const auto schemas = resolve(scan.schemas, scan.checked_schemas, scan.data_crc_verified, "schema", res);
  const auto channels = resolve(scan.channels, scan.checked_channels, scan.data_crc_verified, "channel", res);

  WriterOptions opt;
  opt.compression = Compression::Zstd;
  for (const KeptUnit& u : scan.units)
    if (u.chunk) {
      opt.compression = compression_of(u.compression);
      break;
    }
  opt.profile = scan.header.profile;
  opt.chunk.seconds = 0;             // chunks by size and count only: the output does not depend on timing
  opt.temp_suffix = ".recovering";   // NAME.mcap.tmp may be the input
  Writer w;
  w.open(output, opt);
  const Remap remap(w, schemas, channels, res);
  for (const Found<Metadata>& m : scan.metadata) {
    if (m.check == Check::Failed) {
      res.dropped.push_back(at(m.offset) + "metadata record '" + m.record.name + "' fails its check record's CRC: dropped");
      continue;
    }
    if (m.check == Check::None && !scan.data_crc_verified)
      res.unverified.push_back(at(m.offset) + "metadata record '" + m.record.name + "' (no check record)");
    w.add_metadata(m.record.name, m.record.metadata);
    ++res.metadata;
  }
  std::map<uint16_t, uint64_t> orphans;  // messages on channels not kept
  auto keep = [&](const Message& m) {
    const uint16_t ch = remap.channel(m.channel_id);
    if (ch == 0) {
      ++orphans[m.channel_id];
      return;
    }
    w.write(ch, m.sequence, m.log_time, m.publish_time, m.data.data(), m.data.size());
    ++res.messages;
  };
  for (const KeptUnit& u : scan.units) {
    const std::vector<uint8_t> b = in.read(u.offset + kRecordPrefix, u.length - kRecordPrefix, "record");
    ByteCursor c(in.path(), u.offset + kRecordPrefix, b.data(), b.size());
    if (!u.chunk) {
      keep(decode_message(c));
      continue;
    }
    Catalog scratch;
    for (const Message& m : parse_chunk(in, u.offset, c, scratch, nullptr, false)) keep(m);
    ++res.chunks_kept;
  }
  for (const auto& [id, n] : orphans)
    res.dropped.push_back(std::to_string(n) + " messages on channel " + std::to_string(id) +
                          ", whose channel record is lost");
  w.close();
  return res;
}

void refuse_self_overwrite(const std::string& input, const std::string& output) {
  if (input == output || input == output + ".recovering")
    throw Error(input + ": recover would overwrite its input; name another output");
}

}  // namespace

std::string default_recover_output(const std::string& input) {
  if (ends_with(input, ".mcap.tmp")) return input.substr(0, input.size() - 4);
  if (ends_with(input, ".mcap")) return input.substr(0, input.size() - 5) + ".recovered.mcap";
  return input + ".recovered.mcap";
}

RecoverResult recover(const std::string& input, const std::string& output) {
  refuse_self_overwrite(input, output);
  const InputFile in(input);
  return recover_from(in, output);
}

RecoverResult recover(const std::string& name, std::vector<uint8_t> bytes, const std::string& output) {
  refuse_self_overwrite(name, output);
  const InputFile in(name, std::move(bytes));
  return recover_from(in, output);
}

}  // namespace gnc::mcap
