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
  sink_.open(o_.out_path, o_.topics, o_.compression);
  for (const mcap::Metadata& m : o_.metadata) sink_.add_metadata(m);
  bus_ = std::make_unique<dds::DdsBus>(o_.dds, "gnc-recorder");
  // The handler runs on the writing thread (the bus's poll()).
  for (msg::Topic t : o_.topics) bus_->subscribe(t, [this](const msg::Message& m) { sink_.write(m, now_ns()); });
  stop_ = false;
  thread_ = std::thread([this] { loop(); });
}

void Recorder::loop() {
  try {
    while (!stop_) bus_->poll(0.05);
    const auto limit = std::chrono::steady_clock::now() + std::chrono::duration<double>(o_.drain_limit_s);
    while (std::chrono::steady_clock::now() < limit && bus_->poll(o_.quiet_s)) {
    }
  } catch (...) {
    error_ = std::current_exception();
  }
}

TopicCounts Recorder::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  bus_.reset();
  if (error_) std::rethrow_exception(error_);
  sink_.close();
  return sink_.counts();
}

int Recorder::matched_writers(msg::Topic t) const {
  if (!bus_ || std::find(o_.topics.begin(), o_.topics.end(), t) == o_.topics.end()) return 0;
  return bus_->matched_writers(t);
}

}  // namespace gnc::recorder
