// In-memory bus: a FIFO of published messages dispatched to subscribers in order, on the
// caller's thread. Several node objects share one bus in `gnc launch --in-process`.
#pragma once

#include <array>
#include <cstddef>
#include <deque>
#include <vector>

#include "gnc/bus/bus.hpp"

namespace gnc::bus {

class InProcessBus final : public Bus {
 public:
  void publish(const msg::Message& m) override;
  void subscribe(msg::Topic t, Handler h) override;
  // Delivers queued messages (and those their handlers publish) until the queue is empty.
  // Returns the number of messages delivered.
  std::size_t run();
  std::size_t pending() const { return queue_.size(); }

 private:
  std::deque<msg::Message> queue_;
  std::array<std::vector<Handler>, msg::kTopicCount> handlers_;
};

}  // namespace gnc::bus
