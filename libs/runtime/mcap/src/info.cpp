#include "gnc/mcap/info.hpp"

#include <ctime>
#include <iomanip>
#include <map>
#include <sstream>

namespace gnc::mcap {
namespace {

std::string seconds(uint64_t ns) {
  std::ostringstream o;
  o << ns / 1000000000u << '.' << std::setw(9) << std::setfill('0') << ns % 1000000000u;
  return o.str();
}

std::string label(const char* name) {
  std::string s = std::string(name) + ":";
  s.resize(19, ' ');
  return s;
}

}  // namespace

std::string format_time_ns(uint64_t ns) {
  const std::time_t t = static_cast<std::time_t>(ns / 1000000000u);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  std::ostringstream o;
  o << buf << '.' << std::setw(9) << std::setfill('0') << ns % 1000000000u << " UTC ("
    << seconds(ns) << ')';
  return o.str();
}

std::string format_bytes(uint64_t bytes) {
  static const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024.0 && u < 4) {
    v /= 1024.0;
    ++u;
  }
  std::ostringstream o;
  if (u == 0)
    o << bytes << " B";
  else
    o << std::fixed << std::setprecision(1) << v << ' ' << units[u];
  return o.str();
}

std::string info_text(const Reader& r) {
  const Statistics& st = r.statistics();
  std::map<std::string, int> compressions;
  for (const ChunkIndex& ci : r.chunk_indexes())
    ++compressions[ci.compression.empty() ? "none" : ci.compression];
  std::ostringstream o;
  o << label("Files") << r.path() << '\n';
  o << label("Bag size") << format_bytes(r.file_size()) << '\n';
  o << label("Storage id") << "mcap\n";
  o << label("Profile") << (r.header().profile.empty() ? "(none)" : r.header().profile) << '\n';
  o << label("Library") << r.header().library << '\n';
  const bool any = st.message_count > 0;
  o << label("Duration") << seconds(any ? st.message_end_time - st.message_start_time : 0)
    << "s\n";
  o << label("Start") << (any ? format_time_ns(st.message_start_time) : "-") << '\n';
  o << label("End") << (any ? format_time_ns(st.message_end_time) : "-") << '\n';
  o << label("Messages") << st.message_count << '\n';
  o << label("Chunks") << r.chunk_indexes().size();
  if (!compressions.empty()) {
    o << " (";
    const char* sep = "";
    for (const auto& [name, n] : compressions) {
      o << sep << name << ": " << n;
      sep = ", ";
    }
    o << ')';
  }
  o << '\n';
  o << label("Topic information");
  if (r.channels().empty()) o << '\n';
  bool first = true;
  for (const auto& [id, ch] : r.channels()) {
    if (!first) o << std::string(19, ' ');
    first = false;
    auto sc = r.schemas().find(ch.schema_id);
    auto n = st.channel_message_counts.find(id);
    o << "Topic: " << ch.topic
      << " | Type: " << (sc == r.schemas().end() ? "(no schema)" : sc->second.name)
      << " | Count: " << (n == st.channel_message_counts.end() ? 0 : n->second)
      << " | Serialization Format: " << ch.message_encoding << '\n';
  }
  return o.str();
}

}  // namespace gnc::mcap
