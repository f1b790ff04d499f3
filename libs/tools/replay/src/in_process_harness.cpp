#include "in_process_harness.hpp"

#include "gnc/nodes/node_factory.hpp"
#include "gnc/replay/drive.hpp"

namespace gnc::replay::detail {

InProcessHarness::InProcessHarness(msg::NodeId id, const scenario::Scenario& s) {
  // Collectors first: they see the node's start-up outputs too.
  for (int i = 0; i < msg::kTopicCount; ++i)
    bus_.subscribe(static_cast<msg::Topic>(i), [this, id](const msg::Message& m) {
      if (is_output(id, m)) outputs_.push_back(m);
    });
  node_ = nodes::make_node(id, s, bus_);
}

void InProcessHarness::start() {
  node_->start();
  bus_.run();
}

void InProcessHarness::feed(const msg::Message& m) {
  bus_.publish(m);
  bus_.run();
}

bool InProcessHarness::settle(std::size_t, double) {
  bus_.run();
  return node_->failure().empty();
}

std::string InProcessHarness::finish(double) {
  bus_.run();
  if (!node_->failure().empty()) return node_->failure();
  if (!node_->finished()) return "the node did not finish: it waits for " + node_->waiting_for();
  return {};
}

}  // namespace gnc::replay::detail
