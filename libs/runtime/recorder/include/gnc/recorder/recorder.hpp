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
// called (acknowledged, not yet taken by the listener) are written too; so is every sample
// already queued when that wait ends (a backlog behind a slow disk is not dropped).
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
  std::vector<NamedTopic> extra_topics;    // named topics of project types (named_topics.hpp)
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
  // The writing thread hit an error (e.g. disk full) and stopped; stop() rethrows it.
  bool failed() const { return failed_; }

  // Remote writers matched with the reader of t (0 for a topic not recorded).
  int matched_writers(msg::Topic t) const;
  // Remote writers matched with the reader of extra topic i.
  int matched_extra_writers(std::size_t i) const;
  // Samples per extra topic (valid after stop()).
  const std::vector<std::uint64_t>& extra_counts() const { return sink_.named_counts(); }
  const RecorderOptions& options() const { return o_; }
  const std::string& path() const { return o_.out_path; }

 private:
  void loop();
  bool drain(double timeout_s);

  RecorderOptions o_;
  McapSink sink_;
  std::unique_ptr<dds::DdsBus> bus_;
  std::unique_ptr<NamedTopicEndpoints> extra_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
};

}  // namespace gnc::recorder
