#include "gnc/recorder/recorder.hpp"

#include <algorithm>
#include <chrono>

#include "gnc/dds/dds_bus.hpp"

namespace gnc::recorder {

Recorder::Recorder(RecorderOptions o) : o_(std::move(o)) {}

Recorder::~Recorder() {
  try {
    if (running()) stop();
  } catch (...) {
  }
}

void Recorder::start() {
  sink_.open(o_.out_path, o_.topics, o_.compression, o_.extra_topics);
  for (const mcap::Metadata& m : o_.metadata) sink_.add_metadata(m);
  bus_ = std::make_unique<dds::DdsBus>(o_.dds, "gnc-recorder");
  // The handler runs on the writing thread (the bus's poll()).
  for (msg::Topic t : o_.topics) bus_->subscribe(t, [this](const msg::Message& m) { sink_.write(m, now_ns()); });
  if (!o_.extra_topics.empty())
    extra_ = std::make_unique<NamedTopicEndpoints>(o_.dds, o_.extra_topics, true, "gnc-recorder-extra");
  stop_ = false;
  thread_ = std::thread([this] { loop(); });
}

// Writes what has arrived (waiting up to timeout_s for the first sample); true if anything did.
bool Recorder::drain(double timeout_s) {
  if (!extra_) return bus_->poll(timeout_s);
  bool any = false;
  while (bus_->poll(0.0)) any = true;
  std::pair<std::size_t, msg::Message> s;
  while (extra_->take(s, any ? 0.0 : timeout_s)) {
    sink_.write_named(s.first, s.second, now_ns());
    any = true;
  }
  return any;
}

void Recorder::loop() {
  try {
    while (!stop_) drain(extra_ ? 0.002 : 0.05);
    const auto limit = std::chrono::steady_clock::now() + std::chrono::duration<double>(o_.drain_limit_s);
    auto last = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() < limit &&
           std::chrono::steady_clock::now() - last < std::chrono::duration<double>(o_.quiet_s)) {
      if (drain(0.01)) last = std::chrono::steady_clock::now();
    }
    // What had arrived by then is written too (a backlog of a slow disk); later arrivals are not.
    for (std::size_t n = bus_->pending(); n > 0 && bus_->poll(0.0); --n) {
    }
    std::pair<std::size_t, msg::Message> s;
    for (std::size_t n = extra_ ? extra_->pending() : 0; n > 0 && extra_->take(s, 0.0); --n)
      sink_.write_named(s.first, s.second, now_ns());
  } catch (...) {
    error_ = std::current_exception();
    failed_ = true;
  }
}

TopicCounts Recorder::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  extra_.reset();
  bus_.reset();
  if (error_) std::rethrow_exception(error_);
  sink_.close();
  return sink_.counts();
}

int Recorder::matched_extra_writers(std::size_t i) const { return extra_ ? extra_->matched(i) : 0; }

int Recorder::matched_writers(msg::Topic t) const {
  if (!bus_ || std::find(o_.topics.begin(), o_.topics.end(), t) == o_.topics.end()) return 0;
  return bus_->matched_writers(t);
}

}  // namespace gnc::recorder
