#include "gnc/replay/record_load_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "gnc/dds/domain_lease.hpp"
#include "gnc/dds/shm_clean.hpp"
#include "gnc/dds/topic_types.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/recorder/named_topics.hpp"
#include "gnc/replay/child_process.hpp"

namespace gnc::replay {

namespace {
using Clock = std::chrono::steady_clock;

std::string topic_name(int i) {
  char b[32];
  std::snprintf(b, sizeof b, "gnc/load/%02d", i);
  return b;
}

const char* codec(mcap::Compression c) { return *mcap::compression_name(c) ? mcap::compression_name(c) : "none"; }

// The last progress line `gnc record --progress-s` wrote to its log ("" before the first).
std::string recorder_progress(const std::string& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("gnc record: ", 0) == 0 && line.find(" s: ") != std::string::npos) last = line.substr(12);
  return last;
}

// The peak resident memory `gnc record` printed at its end, in KiB (0 when it did not).
long recorder_peak_kib(const std::string& log) {
  std::ifstream in(log);
  const std::string key = "  peak resident memory ";
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return std::atol(line.c_str() + key.size());
  return 0;
}

// The writers the recorder's readers have matched, from its last progress line (-1 before it).
int recorder_matched(const std::string& log) {
  const std::string p = recorder_progress(log);
  const auto at = p.rfind(" writers matched");
  if (at == std::string::npos) return -1;
  const auto from = p.rfind(' ', at - 1);
  return std::atoi(p.c_str() + (from == std::string::npos ? 0 : from + 1));
}

// The messages in the recorder's file, from its last progress line (-1 before it).
long long recorder_written(const std::string& log) {
  const std::string p = recorder_progress(log);
  const auto at = p.find(" s: ");
  return at == std::string::npos ? -1 : std::atoll(p.c_str() + at + 4);
}

// Stops the recorder process during the run (the transient of LoadTestOptions), continued at
// the latest when this goes out of scope.
class Stall {
 public:
  Stall(int pid, const LoadTestOptions& o) : pid_(pid), from_s_(o.stall_at_s), to_s_(o.stall_at_s + o.stall_s), on_(o.stall_s > 0) {}
  ~Stall() { resume(); }
  Stall(const Stall&) = delete;
  Stall& operator=(const Stall&) = delete;
  void at(double t_s) {
    if (on_ && !stopped_ && t_s >= from_s_ && t_s < to_s_) {
      stopped_ = ::kill(pid_, SIGSTOP) == 0;
      on_ = stopped_;
    } else if (stopped_ && t_s >= to_s_) {
      resume();
    }
  }

 private:
  void resume() {
    if (stopped_) ::kill(pid_, SIGCONT);
    stopped_ = on_ = false;
  }
  int pid_;
  double from_s_, to_s_;
  bool on_, stopped_ = false;
};

// Percentiles p (0..100) of v (sorted in place).
std::vector<double> percentiles(std::vector<double>& v) {
  std::vector<double> out;
  if (v.empty()) return out;
  std::sort(v.begin(), v.end());
  for (double p : kDelayPercentiles)
    out.push_back(v[std::min(v.size() - 1, static_cast<std::size_t>(p / 100.0 * static_cast<double>(v.size())))]);
  return out;
}
}  // namespace

std::uint64_t LoadTestResult::total_published() const {
  std::uint64_t n = 0;
  for (auto v : published) n += v;
  return n;
}
std::uint64_t LoadTestResult::total_recorded() const {
  std::uint64_t n = 0;
  for (auto v : recorded) n += v;
  return n;
}
double LoadTestResult::reliability() const {
  return total_published() ? static_cast<double>(total_recorded()) / static_cast<double>(total_published()) : 1.0;
}
double LoadTestResult::offered_per_s(const LoadTestOptions& o) const { return o.topics * o.rate_hz; }
double LoadTestResult::written_per_s() const { return write_s > 0 ? total_published() / write_s : 0.0; }
double LoadTestResult::recorded_per_s() const { return record_s > 0 ? total_recorded() / record_s : 0.0; }
bool LoadTestResult::kept_up(const LoadTestOptions& o) const {
  const double target = o.rate_hz > 0 ? offered_per_s(o) : written_per_s();
  return complete() && std::abs(recorded_per_s() - target) <= kKeptUpRateTolerance * target;
}

void check(const LoadTestOptions& o) {
  if (o.topics < 1 || o.duration_s <= 0 || o.rate_hz < 0) throw std::invalid_argument("load test: bad topics, rate or duration");
  if (o.stall_at_s < 0 || o.stall_s < 0 || (o.stall_s > 0 && o.stall_at_s + o.stall_s >= o.duration_s))
    throw std::invalid_argument("load test: the recorder's stop (at " + std::to_string(o.stall_at_s) + " s for " +
                                std::to_string(o.stall_s) + " s) must end before the publisher does (" +
                                std::to_string(o.duration_s) + " s)");
}

LoadTestResult run_load_test(const LoadTestOptions& o, std::ostream* progress) {
  check(o);
  LoadTestResult r;
  r.compression = o.compression;
  r.file = o.out_dir + "/load_" + codec(o.compression) + ".mcap";
  dds::DomainLease lease = dds::DomainLease::acquire();
  std::vector<recorder::NamedTopic> topics;
  std::vector<std::string> argv = {o.gnc_bin, "record", "--domain", std::to_string(lease.domain_id()), "--out", r.file,
                                   "--compression", codec(o.compression), "--topics", "gnc/tick", "--progress-s", std::to_string(kRecorderProgress_s)};
  for (int i = 0; i < o.topics; ++i) {
    topics.push_back({topic_name(i), msg::Topic::ImuSample});
    argv.push_back("--extra-topic");
    argv.push_back(topic_name(i) + "=gnc/imu");
  }
  dds::DdsConfig cfg;
  cfg.domain_id = lease.domain_id();
  cfg.timeout_s = o.timeout_s;
  r.published.assign(topics.size(), 0);
  {
    ChildProcess recorder(argv, r.file + ".log");
    recorder::NamedTopicWriters writers(cfg, topics, "gnc-load-publisher");
    auto next_report = Clock::now() + std::chrono::duration<double>(o.progress_s);
    auto report = [&](const char* what, Clock::time_point start) {
      if (!progress || o.progress_s <= 0 || Clock::now() < next_report) return;
      next_report += std::chrono::duration<double>(o.progress_s);
      char line[160];
      std::snprintf(line, sizeof line, "  %-5s %s %5.0f s  published %-9llu  recorder: ", codec(o.compression), what,
                    std::chrono::duration<double>(Clock::now() - start).count(),
                    static_cast<unsigned long long>(r.total_published()));
      *progress << line << recorder_progress(r.file + ".log") << std::endl;
    };
    const auto match_end = Clock::now() + std::chrono::duration<double>(o.timeout_s);
    for (std::size_t i = 0; i < topics.size(); ++i)
      while (writers.matched(i) < 1) {
        if (Clock::now() > match_end || !recorder.running())
          throw std::runtime_error("load test: the recorder (" + recorder.status_text() + ") did not match " +
                                   topics[i].name + " within " + std::to_string(o.timeout_s) + " s; see " + r.file + ".log");
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    // Discovery is not symmetric in time: the recorder's readers must have matched the writers
    // too, else they treat what comes before as history they joined too late for.
    while (recorder_matched(r.file + ".log") < o.topics) {
      if (Clock::now() > match_end || !recorder.running())
        throw std::runtime_error("load test: the recorder (" + recorder.status_text() + ") did not report its readers "
                                 "matched within " + std::to_string(o.timeout_s) + " s; see " + r.file + ".log");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const auto start = Clock::now();
    const auto end = start + std::chrono::duration<double>(o.duration_s);
    msg::ImuSample s;
    const std::uint64_t sample_bytes = dds::serialize(s).size();  // fixed-size type
    Stall stall(recorder.pid(), o);
    for (std::uint64_t k = 0;; ++k) {
      if (o.rate_hz > 0) {
        const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(k / o.rate_hz));
        if (due >= end) break;
        std::this_thread::sleep_until(due);
      } else if (Clock::now() >= end) {
        break;
      }
      s.tick = static_cast<std::uint32_t>(k);
      s.time_s = o.rate_hz > 0 ? k / o.rate_hz : 0.0;
      s.drag_mps2 = 0.001 * static_cast<double>(k);
      for (std::size_t i = 0; i < topics.size(); ++i) {
        s.lift_mps2 = static_cast<double>(i);
        writers.write(i, s);
        ++r.published[i];
        r.payload_bytes += sample_bytes;
      }
      report("publishing", start);
      stall.at(std::chrono::duration<double>(Clock::now() - start).count());
    }
    const auto last_write = Clock::now();
    r.write_s = std::chrono::duration<double>(last_write - start).count();
    // A recorder behind a loaded machine may lag: allow it the timeout plus ten times the run.
    const auto flush_end = Clock::now() + std::chrono::duration<double>(o.timeout_s + 10.0 * o.duration_s);
    while (recorder_written(r.file + ".log") < static_cast<long long>(r.total_published())) {
      if (Clock::now() >= flush_end || !recorder.running())
        throw std::runtime_error("load test: the recorder (" + recorder.status_text() + ") did not write every sample "
                                 "within the timeout; see " + r.file + ".log");
      report("waiting   ", start);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    r.behind_s = std::chrono::duration<double>(Clock::now() - last_write).count();
    while (!writers.flush(std::min(1.0, std::max(0.0, std::chrono::duration<double>(flush_end - Clock::now()).count())))) {
      if (Clock::now() >= flush_end)
        throw std::runtime_error("load test: samples not acknowledged by the recorder within the timeout");
      report("waiting   ", start);
    }
    r.publish_s = std::chrono::duration<double>(Clock::now() - start).count();
    ::kill(recorder.pid(), SIGINT);
    if (!recorder.wait(o.timeout_s)) throw std::runtime_error("load test: the recorder did not end after SIGINT");
    if (!recorder.exited_cleanly())
      throw std::runtime_error("load test: the recorder ended with " + recorder.status_text() + "; see " + r.file + ".log");
    r.recorder_rss_kib = recorder_peak_kib(r.file + ".log");
  }
  dds::remove_domain_ports(lease.domain_id());
  mcap::Reader reader(r.file);
  reader.verify();
  r.recorded.assign(topics.size(), 0);
  std::set<std::uint16_t> load_channels;
  for (const auto& [id, ch] : reader.channels())
    for (std::size_t i = 0; i < topics.size(); ++i)
      if (ch.topic == topics[i].name) {
        load_channels.insert(id);
        const auto n = reader.statistics().channel_message_counts.find(id);
        r.recorded[i] = n == reader.statistics().channel_message_counts.end() ? 0 : n->second;
      }
  r.file_bytes = reader.file_size();
  std::vector<double> delays;
  delays.reserve(r.total_recorded());
  std::uint64_t first_publish = ~0ull, last_log = 0;
  mcap::MessageStream st = reader.messages();
  for (mcap::Message m; st.next(m);) {
    if (!load_channels.count(m.channel_id)) continue;
    delays.push_back(m.log_time > m.publish_time ? (m.log_time - m.publish_time) / 1e6 : 0.0);
    first_publish = std::min(first_publish, m.publish_time);
    last_log = std::max(last_log, m.log_time);
  }
  r.record_s = last_log > first_publish ? (last_log - first_publish) / 1e9 : 0.0;
  r.delay_ms = percentiles(delays);
  if (!o.keep) {
    std::filesystem::remove(r.file);
    std::filesystem::remove(r.file + ".log");
  }
  return r;
}

std::string load_test_text(const LoadTestOptions& o, const std::vector<LoadTestResult>& results, int runs) {
  std::ostringstream s;
  s << "recorder load test: " << o.topics << " topics x " << (o.rate_hz > 0 ? std::to_string(o.rate_hz) + " Hz" : "max rate")
    << " x " << o.duration_s << " s over DDS (loopback), recorded by `gnc record` in another process";
  if (runs > 1) s << ", " << runs << " runs";
  if (o.stall_s > 0) s << "; the recorder stopped at " << o.stall_at_s << " s for " << o.stall_s << " s";
  s << "\n" << (runs > 1 ? "run  " : "")
    << "codec  published  recorded   complete %  offered/s  written/s  recorded/s  behind s  delay ms p50   p95    "
       "p99    max      peak RSS MiB  file MB\n";
  const std::size_t per_run = results.size() / static_cast<std::size_t>(std::max(1, runs));
  int kept = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const LoadTestResult& r = results[i];
    std::vector<double> d = r.delay_ms;
    d.resize(std::size(kDelayPercentiles), 0.0);
    const bool up = r.kept_up(o);
    kept += up;
    char line[360];
    std::snprintf(line, sizeof line,
                  "%-6s %-10llu %-10llu %-11.6f %-10.0f %-10.0f %-11.0f %-9.2f %-13.3f %-6.2f %-6.2f %-8.1f %-13.1f %.3f%s\n",
                  codec(r.compression), static_cast<unsigned long long>(r.total_published()),
                  static_cast<unsigned long long>(r.total_recorded()), 100.0 * r.reliability(), r.offered_per_s(o),
                  r.written_per_s(), r.recorded_per_s(), r.behind_s, d[0], d[1], d[2], d[3], r.recorder_rss_kib / 1024.0,
                  r.file_bytes / 1e6, !r.complete() ? "   INCOMPLETE" : up ? "" : "   BEHIND");
    if (runs > 1) s << std::left << std::setw(5) << (per_run ? i / per_run + 1 : 1);
    s << line;
  }
  s << kept << " of " << results.size() << " kept up\n";
  s << "(complete: recorded / published, every topic compared; offered: topics x rate; written: what the publisher "
       "achieved; recorded: samples in the file per second from the first write to the last reception; behind: the "
       "recorder's lag when the publisher stopped (to "
    << kRecorderProgress_s
    << " s); delay: log time (reception) - publish time (the writer's timestamp); peak RSS: the recorder process; "
       "kept up: every sample recorded and recorded/s within "
    << 100.0 * kKeptUpRateTolerance << " % of offered/s)\n";
  return s.str();
}

}  // namespace gnc::replay
