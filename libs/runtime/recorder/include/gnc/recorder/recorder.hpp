// The DDS recorder: its own participant on a domain, one reader per selected topic (the topic's
// QoS, docs/topics.md) that takes the samples as the serialized bytes on the wire, and a writing
// thread that polls the readers every `poll_s` and writes what they hold to an McapSink (log
// time = reception time, publish time = the writer's source timestamp).
//
//   Recorder r({cfg, topics, "run.mcap", mcap::Compression::Zstd});
//   r.start();                       // file open (run.mcap.tmp), readers created
//   ... publishers write ...
//   TopicCounts c = r.stop();        // drains the readers, finalises run.mcap
//
// The recorder never slows the run it records (docs/recording.md): its readers acknowledge every
// sample they accept (a sample overwritten before the writing thread took it is counted in
// lost()), and its participant announces a short liveliness lease, so the run's writers drop it
// within lease_s when it dies or stops. A killed recorder loses at most the open chunk.
//
// stop() ends once no sample arrived for `quiet_s` (at most `drain_limit_s` after the call, so
// that a publisher that never pauses cannot hold it), so samples still in flight when it is
// called (acknowledged, not yet taken) are written too.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "gnc/dds/dds_config.hpp"
#include "gnc/recorder/mcap_sink.hpp"

namespace gnc::recorder {

namespace detail {
class RawReaders;
}

struct RecorderOptions {
  dds::DdsConfig dds;
  std::vector<msg::Topic> topics;  // select_topics()
  std::string out_path;
  mcap::Compression compression = mcap::Compression::Zstd;
  // Chunks are closed by size, message count and age (checked at every poll), so a killed
  // recorder loses at most one chunk's worth: 1 s by default.
  mcap::ChunkLimits chunk;
  std::vector<mcap::Metadata> metadata;  // written right after the schemas and channels
  std::vector<NamedTopic> extra_topics;  // named topics of project types (named_topics.hpp)
  // Liveliness lease the recorder's participant announces: the run's writers drop a recorder
  // that died or stopped within it (and stop keeping samples and waiting for it).
  double lease_s = 2.0;
  double poll_s = 0.005;       // the writing thread takes what has arrived this often
  double quiet_s = 0.2;        // stop(): drain until nothing arrives for this long ...
  double drain_limit_s = 2.0;  // ... or this long has passed since stop()
};

// What the writing thread has done so far (any thread may ask).
struct RecorderProgress {
  std::uint64_t written = 0;  // messages in the file (closed chunks and the open one)
  std::uint64_t chunks = 0;   // chunks written
  std::uint64_t lost = 0;     // samples overwritten in a reader before they were taken
  int matched = 0;            // remote writers matched with the readers (all topics)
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
  RecorderProgress progress() const;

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
  bool drain();  // writes what the readers hold; true if anything

  RecorderOptions o_;
  McapSink sink_;
  std::unique_ptr<detail::RawReaders> readers_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
  std::atomic<std::uint64_t> written_{0}, chunks_{0}, lost_{0};
  std::atomic<int> matched_{0};
};

}  // namespace gnc::recorder
