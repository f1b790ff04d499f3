// A LEON2 image linked with the CMake-built flight libraries (scripts/leon2/build-flight.sh):
// prints a value computed by one of them (the wire topic names of libs/flight/msg).
#include <cstdio>

#include "gnc/msg/messages.hpp"

int main() {
  std::printf("topic %s node %s\n", gnc::msg::topic_name(gnc::msg::Topic::Tick),
              gnc::msg::node_name(gnc::msg::NodeId::Bridge));
  return 0;
}
