// The recorder load test (`gnc bench record`): N named topics of type gnc/imu
// ("gnc/load/00" ...) published at a fixed rate for a duration on a leased loopback domain, and
// recorded by `gnc record --extra-topic ...` in another process. Every published sample must be
// in the file: the counts per topic are compared (mcap::Reader, after verify()).
#pragma once

#include <cstdint>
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
};

struct LoadTestResult {
  mcap::Compression compression = mcap::Compression::Zstd;
  std::vector<std::uint64_t> published, recorded;  // per topic
  std::uint64_t payload_bytes = 0;  // serialised bytes of every published sample
  double write_s = 0.0;             // first write to last write
  double publish_s = 0.0;           // first write to last acknowledgement
  std::uint64_t file_bytes = 0;
  std::string file;
  std::uint64_t total_published() const;
  std::uint64_t total_recorded() const;
  bool complete() const { return published == recorded; }
  double reliability() const;       // recorded / published
  double samples_per_s() const;     // recorded / publish_s
  double mb_per_s() const;          // payload MB (1e6 bytes) recorded per second
};

// Throws std::runtime_error when the recorder cannot be started, does not match in time or
// does not finalise its file.
LoadTestResult run_load_test(const LoadTestOptions& o);

std::string load_test_text(const LoadTestOptions& o, const std::vector<LoadTestResult>& results);

}  // namespace gnc::replay
