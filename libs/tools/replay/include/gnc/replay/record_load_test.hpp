// The recorder load test (`gnc bench record`): N named topics of type gnc/imu
// ("gnc/load/00" ...) published at a fixed rate for a duration on a leased loopback domain, and
// recorded by `gnc record --extra-topic ...` in another process. Every published sample must be
// in the file: the counts per topic are compared (mcap::Reader, after verify()). The delay of
// each sample is its log time (reception by the recorder) minus its publish time (the writer's
// source timestamp), both read from the file.
//
// A transient: with stall_s > 0 the recorder process is stopped (SIGSTOP) stall_at_s after the
// first write and continued (SIGCONT) stall_s later, while the publisher keeps writing; the
// recorder must catch up before the publisher ends (behind_s) and lose nothing.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "gnc/mcap/records.hpp"

namespace gnc::replay {

struct LoadTestOptions {
  int topics = 20;
  double rate_hz = 1000.0;  // per topic; 0: as fast as possible
  double duration_s = 60.0;
  mcap::Compression compression = mcap::Compression::Zstd;
  std::string gnc_bin;      // the gnc executable that runs `gnc record`
  std::string out_dir;      // where load_<codec>.mcap is written (and removed unless keep)
  bool keep = false;
  double timeout_s = 30.0;  // discovery and shutdown waits
  double progress_s = 5.0;  // a progress line this often (0: none)
  double stall_at_s = 0.0;  // stop the recorder this long after the first write ...
  double stall_s = 0.0;     // ... for this long (0: never); must end before the publisher does
};

// The recorder's progress period in the load test: the resolution of LoadTestResult::behind_s.
inline constexpr double kRecorderProgress_s = 0.05;
// A run kept up: every sample recorded, and recorded/s within this fraction of offered/s (of
// written/s at the maximum rate).
inline constexpr double kKeptUpRateTolerance = 0.005;

struct LoadTestResult {
  mcap::Compression compression = mcap::Compression::Zstd;
  std::vector<std::uint64_t> published, recorded;  // per topic
  std::uint64_t payload_bytes = 0;  // serialised bytes of every published sample
  double write_s = 0.0;             // first write to last write
  double publish_s = 0.0;           // first write to last acknowledgement
  double record_s = 0.0;            // first publish time to last log time in the file
  // How far behind the recorder was when the publisher stopped: time from the last write until
  // the recorder's progress line counts every published sample in its file.
  double behind_s = 0.0;
  std::vector<double> delay_ms;     // percentiles of log time - publish time: 50, 95, 99, 100
  long recorder_rss_kib = 0;        // the recorder's peak resident memory (its VmHWM at its end)
  std::uint64_t file_bytes = 0;
  std::string file;
  std::uint64_t total_published() const;
  std::uint64_t total_recorded() const;
  bool complete() const { return published == recorded; }
  double reliability() const;         // recorded / published
  double offered_per_s(const LoadTestOptions& o) const;  // topics x rate (0: as fast as possible)
  double written_per_s() const;       // published / write_s: what the publisher achieved
  double recorded_per_s() const;      // recorded / record_s
  bool kept_up(const LoadTestOptions& o) const;  // complete, recorded/s within kKeptUpRateTolerance
};

inline constexpr double kDelayPercentiles[] = {50.0, 95.0, 99.0, 100.0};

// Throws std::invalid_argument for options no run can use (run_load_test checks them first).
void check(const LoadTestOptions& o);

// Prints a progress line to `progress` (if given) every o.progress_s while it publishes and
// while it waits for the recorder. Throws std::runtime_error when the recorder cannot be
// started, does not match in time or does not finalise its file.
LoadTestResult run_load_test(const LoadTestOptions& o, std::ostream* progress = nullptr);

// The table: one row per result (the run number first when runs > 1), then "K of N kept up".
std::string load_test_text(const LoadTestOptions& o, const std::vector<LoadTestResult>& results, int runs = 1);

}  // namespace gnc::replay
