// In-process recording: subscribes the sink to the selected topics of a bus (e.g. the
// InProcessBus of `gnc launch --in-process`), so that every delivered message is written, on
// the bus's dispatch thread, with its delivery time as log time. Call it before the run
// starts, so that it sees every message.
#pragma once

#include <vector>

#include "gnc/bus/bus.hpp"
#include "gnc/recorder/mcap_sink.hpp"

namespace gnc::recorder {

// sink must be open and outlive every dispatch of the bus.
void tap_bus(bus::Bus& bus, McapSink& sink, const std::vector<msg::Topic>& topics);

}  // namespace gnc::recorder
