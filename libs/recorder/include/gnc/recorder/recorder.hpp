// The DDS recorder: its own DdsBus participant on a domain, one reader per selected topic
// (the topic's own QoS, docs/topics.md), and a writing thread that takes the samples from the
// bus's FIFO and writes them to an McapSink (log time = publish time = time of dispatch from
// the FIFO, system clock; the bus does not expose the source timestamp).
//
//   Recorder r({cfg, topics, "run.mcap", mcap::Compression::Zstd});
//   r.start();                       // file open (run.mcap.tmp), readers created
//   ... publishers write ...
//   TopicCounts c = r.stop();        // drains the FIFO, finalises run.mcap
//
// stop() ends once no sample arrived for `quiet_s` (at most `drain_limit_s` after the call, so
// that a publisher that never pauses cannot hold it), so samples still in flight when it is
// called (acknowledged, not yet taken by the listener) are written too.
#pragma once

#include <atomic>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "gnc/dds/dds_config.hpp"
#include "gnc/recorder/mcap_sink.hpp"

namespace gnc::dds {
class DdsBus;
}

namespace gnc::recorder {

struct RecorderOptions {
  dds::DdsConfig dds;
  std::vector<msg::Topic> topics;  // select_topics()
  std::string out_path;
  mcap::Compression compression = mcap::Compression::Zstd;
  std::vector<mcap::Metadata> metadata;  // written right after the schemas and channels
  double quiet_s = 0.2;        // stop(): drain until nothing arrives for this long ...
  double drain_limit_s = 2.0;  // ... or this long has passed since stop()
};

class Recorder {
 public:
  explicit Recorder(RecorderOptions o);
  ~Recorder();  // stops (finalising the file) if still running; never throws
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Opens the file, creates the participant and the readers, starts the writing thread.
  // Throws mcap::Error (file) or std::runtime_error (DDS).
  void start();
  // Stops the thread after draining, closes the file and returns the per-topic counts.
  // Rethrows an error the writing thread hit (e.g. disk full).
  TopicCounts stop();
  bool running() const { return thread_.joinable(); }

  // Remote writers matched with the reader of t (0 for a topic not recorded).
  int matched_writers(msg::Topic t) const;
  const RecorderOptions& options() const { return o_; }
  const std::string& path() const { return o_.out_path; }

 private:
  void loop();

  RecorderOptions o_;
  McapSink sink_;
  std::unique_ptr<dds::DdsBus> bus_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;
};

}  // namespace gnc::recorder
