#include "type_ops.hpp"

#include "gnc/dds/convert.hpp"
#include "gnc/idl/BankCommandPubSubTypes.h"
#include "gnc/idl/ImuSamplePubSubTypes.h"
#include "gnc/idl/NavEstimatePubSubTypes.h"
#include "gnc/idl/NodeStatusPubSubTypes.h"
#include "gnc/idl/ReferenceTrajectoryPubSubTypes.h"
#include "gnc/idl/RunResultPubSubTypes.h"
#include "gnc/idl/TickPubSubTypes.h"
#include "gnc/idl/TruthStatePubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;

namespace gnc::recorder::detail {
namespace {

template <class M, class Idl, class PubSub>
struct TypeOpsT final : TypeOps {
  fdds::TopicDataType* new_type() const override { return new PubSub(); }
  bool write(fdds::DataWriter& w, const msg::Message& m) const override {
    Idl d = dds::to_idl(std::get<M>(m));
    return w.write(&d);
  }
};

}  // namespace

const TypeOps& type_ops(msg::Topic t) {
  static const TypeOpsT<msg::Tick, idl::Tick, idl::TickPubSubType> tick;
  static const TypeOpsT<msg::TruthState, idl::TruthState, idl::TruthStatePubSubType> truth;
  static const TypeOpsT<msg::ImuSample, idl::ImuSample, idl::ImuSamplePubSubType> imu;
  static const TypeOpsT<msg::NavEstimate, idl::NavEstimate, idl::NavEstimatePubSubType> nav;
  static const TypeOpsT<msg::ReferenceTrajectory, idl::ReferenceTrajectory, idl::ReferenceTrajectoryPubSubType> ref;
  static const TypeOpsT<msg::BankCommand, idl::BankCommand, idl::BankCommandPubSubType> bank;
  static const TypeOpsT<msg::NodeStatus, idl::NodeStatus, idl::NodeStatusPubSubType> status;
  static const TypeOpsT<msg::RunResult, idl::RunResult, idl::RunResultPubSubType> result;
  const TypeOps* all[msg::kTopicCount] = {&tick, &truth, &imu, &nav, &ref, &bank, &status, &result};
  return *all[static_cast<int>(t)];
}

}  // namespace gnc::recorder::detail
