#include "gnc/msg/messages.hpp"

namespace gnc::msg {

const char* topic_name(Topic t) {
  switch (t) {
    case Topic::Tick: return "gnc/tick";
    case Topic::TruthState: return "gnc/truth_state";
    case Topic::ImuSample: return "gnc/imu";
    case Topic::NavEstimate: return "gnc/nav_estimate";
    case Topic::ReferenceTrajectory: return "gnc/reference_trajectory";
    case Topic::BankCommand: return "gnc/bank_command";
    case Topic::NodeStatus: return "gnc/node_status";
    case Topic::RunResult: return "gnc/run_result";
  }
  return "gnc/unknown";
}

const char* node_name(NodeId n) {
  switch (n) {
    case NodeId::Environment: return "environment";
    case NodeId::Navigation: return "navigation";
    case NodeId::TrajectoryUpdate: return "trajectory_update";
    case NodeId::DragTracking: return "drag_tracking";
    case NodeId::Bridge: return "bridge";
  }
  return "unknown";
}

}  // namespace gnc::msg
