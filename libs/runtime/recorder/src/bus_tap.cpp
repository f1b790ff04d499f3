#include "gnc/recorder/bus_tap.hpp"

namespace gnc::recorder {

void tap_bus(bus::Bus& bus, McapSink& sink, const std::vector<msg::Topic>& topics) {
  for (msg::Topic t : topics) bus.subscribe(t, [&sink](const msg::Message& m) { sink.write(m, now_ns()); });
}

}  // namespace gnc::recorder
