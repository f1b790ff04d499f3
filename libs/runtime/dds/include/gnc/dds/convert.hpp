// Conversions between the project's topic values (gnc::msg) and the fastddsgen-generated
// types (gnc::idl, from idl/*.idl), both directions, every field. from_idl throws
// std::invalid_argument naming the type and field when an enum holds a value gnc::msg lacks.
#pragma once

#include "gnc/idl/BankCommand.h"
#include "gnc/idl/ImuSample.h"
#include "gnc/idl/NavEstimate.h"
#include "gnc/idl/NodeStatus.h"
#include "gnc/idl/ReferenceTrajectory.h"
#include "gnc/idl/RunResult.h"
#include "gnc/idl/Tick.h"
#include "gnc/idl/TruthState.h"
#include "gnc/msg/messages.hpp"

namespace gnc::dds {

idl::Tick to_idl(const msg::Tick& m);
idl::TruthState to_idl(const msg::TruthState& m);
idl::ImuSample to_idl(const msg::ImuSample& m);
idl::NavEstimate to_idl(const msg::NavEstimate& m);
idl::ReferenceTrajectory to_idl(const msg::ReferenceTrajectory& m);
idl::BankCommand to_idl(const msg::BankCommand& m);
idl::NodeStatus to_idl(const msg::NodeStatus& m);
idl::RunResult to_idl(const msg::RunResult& m);

msg::Tick from_idl(const idl::Tick& d);
msg::TruthState from_idl(const idl::TruthState& d);
msg::ImuSample from_idl(const idl::ImuSample& d);
msg::NavEstimate from_idl(const idl::NavEstimate& d);
msg::ReferenceTrajectory from_idl(const idl::ReferenceTrajectory& d);
msg::BankCommand from_idl(const idl::BankCommand& d);
msg::NodeStatus from_idl(const idl::NodeStatus& d);
msg::RunResult from_idl(const idl::RunResult& d);

}  // namespace gnc::dds
