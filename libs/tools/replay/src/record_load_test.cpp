#include "gnc/replay/record_load_test.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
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
double LoadTestResult::samples_per_s() const { return publish_s > 0 ? total_recorded() / publish_s : 0.0; }
double LoadTestResult::mb_per_s() const {
  const double per_sample = total_published() ? static_cast<double>(payload_bytes) / total_published() : 0.0;
  return publish_s > 0 ? total_recorded() * per_sample / publish_s / 1e6 : 0.0;
}

LoadTestResult run_load_test(const LoadTestOptions& o) {
  if (o.topics < 1 || o.duration_s <= 0 || o.rate_hz < 0) throw std::invalid_argument("load test: bad topics, rate or duration");
  LoadTestResult r;
  r.compression = o.compression;
  r.file = o.out_dir + "/load_" + codec(o.compression) + ".mcap";
  dds::DomainLease lease = dds::DomainLease::acquire();
  std::vector<recorder::NamedTopic> topics;
  std::vector<std::string> argv = {o.gnc_bin, "record", "--domain", std::to_string(lease.domain_id()), "--out", r.file,
                                   "--compression", codec(o.compression), "--topics", "gnc/tick"};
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
    const auto match_end = Clock::now() + std::chrono::duration<double>(o.timeout_s);
    for (std::size_t i = 0; i < topics.size(); ++i)
      while (writers.matched(i) < 1) {
        if (Clock::now() > match_end || !recorder.running())
          throw std::runtime_error("load test: the recorder (" + recorder.status_text() + ") did not match " +
                                   topics[i].name + " within " + std::to_string(o.timeout_s) + " s; see " + r.file + ".log");
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    const auto start = Clock::now();
    const auto end = start + std::chrono::duration<double>(o.duration_s);
    msg::ImuSample s;
    const std::uint64_t sample_bytes = dds::serialize(s).size();  // fixed-size type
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
    }
    r.write_s = std::chrono::duration<double>(Clock::now() - start).count();
    // A recorder behind a loaded machine may lag: allow it the timeout plus ten times the run.
    if (!writers.flush(o.timeout_s + 10.0 * o.duration_s))
      throw std::runtime_error("load test: samples not acknowledged by the recorder within the timeout");
    r.publish_s = std::chrono::duration<double>(Clock::now() - start).count();
    ::kill(recorder.pid(), SIGINT);
    if (!recorder.wait(o.timeout_s)) throw std::runtime_error("load test: the recorder did not end after SIGINT");
    if (!recorder.exited_cleanly())
      throw std::runtime_error("load test: the recorder ended with " + recorder.status_text() + "; see " + r.file + ".log");
  }
  dds::remove_domain_ports(lease.domain_id());
  mcap::Reader reader(r.file);
  reader.verify();
  r.recorded.assign(topics.size(), 0);
  for (const auto& [id, ch] : reader.channels())
    for (std::size_t i = 0; i < topics.size(); ++i)
      if (ch.topic == topics[i].name) {
        const auto n = reader.statistics().channel_message_counts.find(id);
        r.recorded[i] = n == reader.statistics().channel_message_counts.end() ? 0 : n->second;
      }
  r.file_bytes = reader.file_size();
  if (!o.keep) {
    std::filesystem::remove(r.file);
    std::filesystem::remove(r.file + ".log");
  }
  return r;
}

std::string load_test_text(const LoadTestOptions& o, const std::vector<LoadTestResult>& results) {
  std::ostringstream s;
  s << "recorder load test: " << o.topics << " topics x " << (o.rate_hz > 0 ? std::to_string(o.rate_hz) + " Hz" : "max rate")
    << " x " << o.duration_s << " s over DDS (loopback), recorded by `gnc record` in another process\n";
  s << "codec  published  recorded   reliability  samples/s    MB/s     file MB  writes/s (offered)\n";
  for (const LoadTestResult& r : results) {
    char line[200];
    std::snprintf(line, sizeof line, "%-6s %-10llu %-10llu %-12.6f %-12.0f %-8.3f %-8.3f %.0f%s\n", codec(r.compression),
                  static_cast<unsigned long long>(r.total_published()), static_cast<unsigned long long>(r.total_recorded()),
                  100.0 * r.reliability(), r.samples_per_s(), r.mb_per_s(), r.file_bytes / 1e6,
                  r.write_s > 0 ? r.total_published() / r.write_s : 0.0,
                  r.complete() ? "" : "   INCOMPLETE");
    s << line;
  }
  s << "(reliability in %: recorded / published, every topic compared; samples/s and MB/s: recorded samples and their "
       "CDR bytes per second of publishing, first write to last acknowledgement; writes/s: what the publisher achieved against the offered rate)\n";
  return s.str();
}

}  // namespace gnc::replay
