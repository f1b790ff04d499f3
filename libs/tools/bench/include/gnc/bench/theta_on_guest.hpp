// The online feedback law Theta on the LEON2 guest (QEMU user mode, `qemu-sparc -cpu LEON2`,
// image BUILD/leon2/gnc_bench_guest_user.elf from scripts/leon2/build-guest-bench.sh): the
// catalog file, the entry problem's on-board model (wire::TrackerSetup) and parameter samples
// go to the guest's stdin; it decodes the catalog with the streaming decoder and returns each
// update's z. With counting, the icount plugin records one interval per stretch between two of
// Theta's clock readings (scripts/leon2/guest_bench/main.cpp); replay_parts turns them into the
// Table 6.6 breakdown by running the same update on the host with a clock that returns the
// guest's cumulative counts.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "gnc/feedback_law/theta.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace gnc::bench {

struct ThetaGuestInput {
  std::string catalog_path;
  std::vector<std::uint8_t> setup;  // wire::encode(TrackerSetup) for mars_entry/time catalogs, else empty
  double target_velocity = 0.0;     // v_target of (6.16a) (nodes::make_entry_problem)
  int corrector_iterations = 15;    // tolerance 0, contraction/defect criteria off (gnc bench guidance)
  // true: the options the trajectory update flies (feedback_law::ThetaOptions{}), stopping when
  // converged; corrector_iterations is then ignored.
  bool as_flown = false;
  std::vector<Eigen::VectorXd> samples;
};

struct ThetaGuestRun {
  std::vector<Eigen::VectorXd> z;        // per sample
  std::vector<int> iterations;           // corrector iterations per sample
  std::vector<bool> valid;               // Theta's verdict per sample
  std::vector<std::uint32_t> readings;   // clock readings per update
  // Per sample, per interval (readings + 1 of them): instructions and estimated LEON2 us at
  // 80 MHz (scripts/leon2/cycles.sh); empty without counting.
  std::vector<std::vector<double>> instructions, time_us;
  std::uint32_t heap_decoded = 0, heap_end = 0;  // guest heap in bytes after decoding, at the end
  std::uintmax_t catalog_bytes = 0;
};

// Runs the guest; count: with the instruction-counting plugin. Throws std::runtime_error with
// the guest's message, a missing image (and the command that builds it) or a missing QEMU.
ThetaGuestRun run_theta_on_guest(const ThetaGuestInput& in, bool count);

// Samples as gnc bench guidance draws them: points of T_dense perturbed by
// u * relative * max(|p_j|, 1e-2), u uniform in [-1, 1) from std::mt19937_64(seed).
std::vector<Eigen::VectorXd> theta_samples(const feedback_law::Catalog& c, int n, double relative = 1e-3,
                                           unsigned long long seed = 1);

// Theta's breakdown in the units of `per_interval` (one sample's guest intervals): runs
// theta.update(p) with a clock that returns their running sums. Throws if the host update reads
// the clock a different number of times than the guest did (another code path).
feedback_law::ThetaTimings replay_parts(feedback_law::Theta& theta, const Eigen::VectorXd& p,
                                        const std::vector<double>& per_interval);

}  // namespace gnc::bench
