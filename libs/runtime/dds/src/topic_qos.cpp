#include "gnc/dds/topic_qos.hpp"

#include "duration.hpp"

namespace gnc::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

struct Policy {
  fdds::DurabilityQosPolicyKind durability;
  fdds::HistoryQosPolicyKind history;
  int depth;  // KEEP_LAST depth; KEEP_ALL: sample limit
};

Policy policy(msg::Topic t) {
  switch (t) {
    case msg::Topic::ReferenceTrajectory:
      return {fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, kReferenceDepth};
    case msg::Topic::NodeStatus:
      return {fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, kStatusDepth};
    case msg::Topic::RunResult:
      return {fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, kResultDepth};
    default:
      return {fdds::VOLATILE_DURABILITY_QOS, fdds::KEEP_ALL_HISTORY_QOS, kStreamSampleLimit};
  }
}

// Plain CDR (XCDR1), stated on every writer and reader (docs/topics.md): a peer of another vendor
// that writes XCDR2 then fails to match visibly instead of by default. Fast DDS 2.9 keeps a
// reader's representation in its type consistency.
fdds::DataRepresentationQosPolicy& representation(fdds::DataWriterQos& q) { return q.representation(); }
fdds::DataRepresentationQosPolicy& representation(fdds::DataReaderQos& q) { return q.type_consistency().representation; }

template <typename Qos>
void apply(Qos& q, msg::Topic t) {
  const Policy p = policy(t);
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = p.durability;
  q.history().kind = p.history;
  q.history().depth = p.depth;
  q.resource_limits().max_samples = p.depth;
  q.resource_limits().max_samples_per_instance = p.depth;
  q.resource_limits().max_instances = 1;  // keyless topics
  q.resource_limits().allocated_samples = p.depth < 100 ? p.depth : 100;
  q.data_sharing().off();
  representation(q).m_value = {fdds::XCDR_DATA_REPRESENTATION};
}

}  // namespace

fdds::DataWriterQos writer_qos(msg::Topic t, double timeout_s) {
  fdds::DataWriterQos q;
  apply(q, t);
  // A KEEP_ALL writer keeps, per matched reader, the list of its unacknowledged samples; Fast DDS
  // 2.9 grows that list by one element (a copy of the whole list) at a time beyond
  // allocated_samples, so a reader whose acknowledgements lag made every write slower the
  // longer the backlog: reserve the limit at once (docs/topics.md).
  if (q.history().kind == fdds::KEEP_ALL_HISTORY_QOS)
    q.resource_limits().allocated_samples = q.resource_limits().max_samples;
  q.reliability().max_blocking_time = detail::dds_duration(timeout_s);
  q.reliable_writer_qos().times.heartbeatPeriod = detail::dds_duration(kHeartbeatPeriod_s);
  return q;
}

fdds::DataReaderQos reader_qos(msg::Topic t) {
  fdds::DataReaderQos q;
  apply(q, t);
  return q;
}

}  // namespace gnc::dds
