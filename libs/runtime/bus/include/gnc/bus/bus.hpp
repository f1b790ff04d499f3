// The transport seen by node logic: publish a message, subscribe to a topic.
// Implementations: InProcessBus (this library) and DdsBus (libs/runtime/dds). Node classes
// (libs/runtime/nodes) are written against this interface only, so that the same class runs
// in one process or as a separate DDS process with identical results.
#pragma once

#include <functional>

#include "gnc/msg/messages.hpp"

namespace gnc::bus {

using Handler = std::function<void(const msg::Message&)>;

class Bus {
 public:
  virtual ~Bus() = default;
  // Publishes a message on the topic of its type. Never delivers re-entrantly: handlers run
  // later, one at a time, from the bus's dispatch loop.
  virtual void publish(const msg::Message& m) = 0;
  // Registers a handler for every message of a topic (including the bus owner's own).
  virtual void subscribe(msg::Topic t, Handler h) = 0;
};

}  // namespace gnc::bus
