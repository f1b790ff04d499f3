#include "gnc/nodes/update_stats.hpp"

namespace gnc::nodes {

void UpdateStats::add(const trajectory_update::Verdict& v, bool valid, unsigned computed_tick) {
  ++outcomes[v.outcome];
  if (valid) {
    ++accepted;
    tau_last_accepted = v.tau;
    tick_last_accepted = computed_tick;
  } else {
    ++rejected;
  }
  tau_last = v.tau;
}

}  // namespace gnc::nodes
