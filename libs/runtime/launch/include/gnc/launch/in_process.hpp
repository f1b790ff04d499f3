// `gnc launch --in-process`: the four node classes in one process over an InProcessBus, the
// same classes and the same lockstep protocol as the distributed run, hence the same results.
// With guidance.target leon2-qemu the bridge node (libs/runtime/bridge) and its guest process take the
// drag-tracking node's place, as in the distributed run.
#pragma once

#include <string>

#include "gnc/nodes/run_log.hpp"
#include "gnc/recorder/mcap_sink.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::launch {

struct InProcessRun {
  nodes::RunSummary summary;
  std::string trajectory_csv;
  std::string summary_json;  // deterministic part (no transport/nodes)
  std::string leon2_link_json;  // guidance.target leon2-qemu: the bridge's LinkStats; else empty
};

// record: an open sink that receives every message of the run (tapped on the bus before the
// nodes exist); nullptr: no recording.
InProcessRun run_in_process(const scenario::Scenario& s, recorder::McapSink* record = nullptr);

}  // namespace gnc::launch
