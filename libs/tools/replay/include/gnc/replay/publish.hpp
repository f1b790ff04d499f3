// `gnc replay FILE`: republishes a recording over DDS (loopback-only participants).
//   timed:    every selected sample at its recorded time offset divided by `rate` (0: as fast as
//             possible), from `start_offset_s` into the recording, once or, with `loop`, until
//             `stop` is set;
//   lockstep: tick by tick (tick_group) instead of wall time. The nodes whose topics are not
//             selected are live (started by the user, e.g. gnc-navigation --domain D); the
//             replay stands in for the others (stand-in participants, so the live nodes' own
//             discovery gating is met), publishes the inputs of tick k, and waits until the live
//             nodes have published what the recording holds from them up to tick k, as the
//             environment does. The environment's topics must be selected (the replay owns the
//             clock).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "gnc/dds/dds_config.hpp"
#include "gnc/replay/recording.hpp"

namespace gnc::replay {

struct PublishOptions {
  dds::DdsConfig dds;                 // domain, write timeout, DDS-Security identity; loopback transports
  // Lockstep with live nodes on a secured run: the keystore whose node identities the
  // stand-ins join with (the stand-in of node x as x); empty: dds.security for all, or none.
  std::string keystore;
  std::vector<msg::Topic> topics;     // empty: every topic of the recording
  double rate = 1.0;                  // timed: 1 = recorded speed, 0 = as fast as possible
  double start_offset_s = 0.0;        // timed: skip this much of the recording's start
  bool loop = false;                  // timed: repeat until *stop
  bool lockstep = false;
  int wait_subscribers = 0;           // wait (up to dds.timeout_s) for this many readers per topic (not with live nodes)
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to end early
};

struct PublishReport {
  std::uint64_t published = 0;
  std::uint64_t passes = 0;        // timed: completed passes through the recording
  std::uint64_t ticks = 0;         // lockstep: tick groups paced
  std::uint64_t live_outputs = 0;  // lockstep: samples received from the live nodes
  std::vector<msg::NodeId> live;   // lockstep: the live nodes
  double wall_s = 0.0;
  bool stopped = false;            // ended by *stop
};

// Throws std::invalid_argument for inconsistent options and std::runtime_error for DDS
// problems and for live nodes that do not answer within dds.timeout_s (naming what is missing).
PublishReport publish_recording(const Recording& rec, const PublishOptions& o);

}  // namespace gnc::replay
