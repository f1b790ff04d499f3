#include "gnc/recorder/recorder.hpp"

#include <algorithm>
#include <chrono>

#include "raw_readers.hpp"

namespace gnc::recorder {

Recorder::Recorder(RecorderOptions o) : o_(std::move(o)) {}

Recorder::~Recorder() {
  try {
    if (running()) stop();
  } catch (...) {
  }
}

void Recorder::start() {
  sink_.open(o_.out_path, o_.topics, o_.compression, o_.extra_topics, o_.chunk);
  for (const mcap::Metadata& m : o_.metadata) sink_.add_metadata(m);
  // One reader per channel slot of the sink: the project topics, then the named ones.
  std::vector<NamedTopic> all;
  for (msg::Topic t : o_.topics) all.push_back({msg::topic_name(t), t});
  all.insert(all.end(), o_.extra_topics.begin(), o_.extra_topics.end());
  readers_ = std::make_unique<detail::RawReaders>(o_.dds, all, detail::RawReaderSettings{o_.lease_s});
  stop_ = false;
  thread_ = std::thread([this] { loop(); });
}

bool Recorder::drain() {
  std::vector<detail::RawSample> batch;
  readers_->take(batch);
  for (const detail::RawSample& s : batch) sink_.write_raw(s.topic, s.bytes.data(), s.bytes.size(), s.log_ns, s.publish_ns);
  sink_.flush_due();
  written_ = sink_.total();
  chunks_ = sink_.chunks();
  lost_ = readers_->lost();
  matched_ = readers_->matched_total();
  return !batch.empty();
}

void Recorder::loop() {
  try {
    const auto period = std::chrono::duration<double>(o_.poll_s);
    while (!stop_)
      if (!drain()) std::this_thread::sleep_for(period);
    const auto limit = std::chrono::steady_clock::now() + std::chrono::duration<double>(o_.drain_limit_s);
    auto last = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() < limit &&
           std::chrono::steady_clock::now() - last < std::chrono::duration<double>(o_.quiet_s)) {
      if (drain())
        last = std::chrono::steady_clock::now();
      else
        std::this_thread::sleep_for(period);
    }
  } catch (...) {
    error_ = std::current_exception();
    failed_ = true;
  }
}

TopicCounts Recorder::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  readers_.reset();
  if (error_) std::rethrow_exception(error_);
  sink_.close();
  chunks_ = sink_.chunks();
  return sink_.counts();
}

RecorderProgress Recorder::progress() const { return {written_, chunks_, lost_, matched_}; }

int Recorder::matched_extra_writers(std::size_t i) const {
  return readers_ && i < o_.extra_topics.size() ? readers_->matched(o_.topics.size() + i) : 0;
}

int Recorder::matched_writers(msg::Topic t) const {
  const auto it = std::find(o_.topics.begin(), o_.topics.end(), t);
  if (!readers_ || it == o_.topics.end()) return 0;
  return readers_->matched(static_cast<std::size_t>(it - o_.topics.begin()));
}

}  // namespace gnc::recorder
