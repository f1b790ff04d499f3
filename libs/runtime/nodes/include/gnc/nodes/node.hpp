// What the runners (in-process and DDS) need from a node class: start it, know when it has
// finished and how, and what it is waiting for (for timeout messages).
#pragma once

#include <string>

#include "gnc/msg/messages.hpp"

namespace gnc::nodes {

class Node {
 public:
  virtual ~Node() = default;
  virtual msg::NodeId id() const = 0;
  // Called once after construction (handlers are registered in the constructor), when the
  // bus is ready: publishes what the node publishes unprompted (Ready status, first tick...).
  virtual void start() = 0;
  // The run is over for this node (RunResult seen or published).
  virtual bool finished() const = 0;
  // A failure the node detected itself (empty if none).
  virtual std::string failure() const { return failure_; }
  // What the node waits for now, e.g. "BankCommand for tick 512".
  virtual std::string waiting_for() const = 0;

 protected:
  std::string failure_;
};

}  // namespace gnc::nodes
