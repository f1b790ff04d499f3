// Per-topic QoS (the reasons are in docs/topics.md):
// - lockstep streams (Tick, TruthState, ImuSample, NavEstimate, BankCommand): RELIABLE,
//   VOLATILE, KEEP_ALL: nothing may be lost, a node joining late has no use for old ticks;
// - ReferenceTrajectory: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST kReferenceDepth: a late joiner
//   gets every reference of the run;
// - NodeStatus: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST kStatusDepth (per writer, i.e. per node);
// - RunResult: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST kResultDepth (published once per run;
//   depth > 1 so that a second result written before the first is acknowledged replaces
//   nothing).
// All writers: heartbeat period 100 ms (bounds the repair of a lost sample), blocking write
// for at most timeout_s, data sharing off (samples always go through the configured SHM/UDP
// transports).
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "gnc/msg/messages.hpp"

namespace gnc::dds {

inline constexpr int kReferenceDepth = 1000;  // > references of any run (one per 10 s)
inline constexpr int kStatusDepth = 100;
inline constexpr int kResultDepth = 16;
inline constexpr int kStreamSampleLimit = 10000;  // KEEP_ALL: unacknowledged samples per writer
inline constexpr double kHeartbeatPeriod_s = 0.1;

eprosima::fastdds::dds::DataWriterQos writer_qos(msg::Topic t, double timeout_s);
eprosima::fastdds::dds::DataReaderQos reader_qos(msg::Topic t);

}  // namespace gnc::dds
