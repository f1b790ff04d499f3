#include "gnc/bus/in_process_bus.hpp"

namespace gnc::bus {

void InProcessBus::publish(const msg::Message& m) { queue_.push_back(m); }

void InProcessBus::subscribe(msg::Topic t, Handler h) {
  handlers_[static_cast<std::size_t>(t)].push_back(std::move(h));
}

std::size_t InProcessBus::run() {
  std::size_t delivered = 0;
  while (!queue_.empty()) {
    msg::Message m = std::move(queue_.front());
    queue_.pop_front();
    for (const Handler& h : handlers_[m.index()]) h(m);
    ++delivered;
  }
  return delivered;
}

}  // namespace gnc::bus
