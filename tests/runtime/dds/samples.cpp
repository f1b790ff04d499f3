#include "samples.hpp"

#include "gnc/dds/domain_lease.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace gnc::dds::test {
namespace {

// Distinct, non-round values: field k of message j from origin o.
double value(std::uint32_t o, int j, int k) {
  return 1000.0 * o + 10.0 * j + k + 0.123456789e-3 * k;
}

std::vector<double> series(std::uint32_t o, int j, int k, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = value(o, j, k) - 1.5e-7 * static_cast<double>(i * i);
  return v;
}

template <typename T>
const T& as(const msg::Message& m) {
  return std::get<T>(m);
}

}  // namespace

std::vector<msg::Message> make_samples(std::uint32_t o, std::size_t n_points) {
  std::vector<msg::Message> out;
  // Constructed in place: a variant temporary moved into the vector draws GCC 12's false
  // -Wmaybe-uninitialized on the alternative's fields.
  auto push = [&out](auto m) { out.emplace_back(std::in_place_type<decltype(m)>, std::move(m)); };
  for (int j = 0; j < 2; ++j) {
    const std::uint32_t u = 100000u * o + 10u * static_cast<std::uint32_t>(j);
    push(msg::Tick{u + 1, value(o, j, 1), u + 2, j == 1});
    push(msg::TruthState{
        u + 3,           value(o, j, 1),  value(o, j, 2),  value(o, j, 3),  value(o, j, 4),
        value(o, j, 5),  value(o, j, 6),  value(o, j, 7),  value(o, j, 8),  value(o, j, 9),
        value(o, j, 10), value(o, j, 11), value(o, j, 12), value(o, j, 13), value(o, j, 14),
        value(o, j, 15), value(o, j, 16), value(o, j, 17), value(o, j, 18), value(o, j, 19)});
    push(msg::ImuSample{u + 4, value(o, j, 1), value(o, j, 2), -value(o, j, 3)});
    push(msg::NavEstimate{u + 5, value(o, j, 1), value(o, j, 2), value(o, j, 3),
                                   value(o, j, 4), value(o, j, 5), value(o, j, 6), value(o, j, 7),
                                   value(o, j, 8), value(o, j, 9), value(o, j, 10), value(o, j, 11),
                                   value(o, j, 12), value(o, j, 13), value(o, j, 14),
                                   value(o, j, 15), value(o, j, 16), value(o, j, 17)});
    msg::ReferenceTrajectory r;
    r.seq = u + 6;
    r.computed_tick = u + 7;
    r.valid_from_tick = u + 8;
    r.valid = j == 0;
    r.source = j == 0 ? msg::ReferenceSource::Sensitivity : msg::ReferenceSource::Fixed;
    r.reason = j == 0 ? "converged (\xce\x94p small)" : "";
    r.iterations = -3 - j;
    const std::size_t n = j == 0 ? n_points : 1;
    r.energy_jkg = series(o, j, 1, n);
    r.drag_mps2 = series(o, j, 2, n);
    r.lod_vertical = series(o, j, 3, n);
    r.time_s = series(o, j, 4, n);
    r.altitude_m = series(o, j, 5, n);
    r.longitude_rad = series(o, j, 6, n);
    r.latitude_rad = series(o, j, 7, n);
    r.velocity_mps = series(o, j, 8, n);
    r.flight_path_rad = series(o, j, 9, n);
    r.heading_rad = series(o, j, 10, n);
    r.bank_rad = j == 0 ? series(o, j, 11, n) : std::vector<double>{};
    push(r);
    push(msg::BankCommand{u + 9, value(o, j, 1), -value(o, j, 2), value(o, j, 3),
                                   value(o, j, 4), -value(o, j, 5), u + 10,
                                   -static_cast<std::int32_t>(u % 1000) - 1});
    push(msg::NodeStatus{j == 0 ? msg::NodeId::Bridge : msg::NodeId::DragTracking,
                                  j == 0 ? msg::NodeState::Failed : msg::NodeState::Running, u + 11,
                                  u + 12, j == 0 ? "waited for gnc/tick" : ""});
    push(msg::RunResult{j == 0 ? msg::RunStatus::Failed : msg::RunStatus::Completed,
                                 j == 0 ? "" : "stop: altitude 10 km", u + 13, value(o, j, 1),
                                 value(o, j, 2), value(o, j, 3), value(o, j, 4), value(o, j, 5),
                                 value(o, j, 6)});
  }
  return out;
}

#define GNC_EQ(f) (x.f == y.f)

bool equal(const msg::Message& a, const msg::Message& b) {
  if (a.index() != b.index()) return false;
  switch (msg::topic_of(a)) {
    case msg::Topic::Tick: {
      const auto &x = as<msg::Tick>(a), &y = as<msg::Tick>(b);
      return GNC_EQ(tick_number) && GNC_EQ(time_s) && GNC_EQ(refs_published) && GNC_EQ(final);
    }
    case msg::Topic::TruthState: {
      const auto &x = as<msg::TruthState>(a), &y = as<msg::TruthState>(b);
      return GNC_EQ(tick) && GNC_EQ(time_s) && GNC_EQ(altitude_m) && GNC_EQ(longitude_rad) &&
             GNC_EQ(latitude_rad) && GNC_EQ(velocity_mps) && GNC_EQ(flight_path_rad) &&
             GNC_EQ(heading_rad) && GNC_EQ(bank_rad) && GNC_EQ(bank_rate_rps) &&
             GNC_EQ(bank_cmd_rad) && GNC_EQ(mass_kg) && GNC_EQ(drag_mps2) && GNC_EQ(lift_mps2) &&
             GNC_EQ(energy_jkg) && GNC_EQ(heat_flux_wm2) && GNC_EQ(dynamic_pressure_pa) &&
             GNC_EQ(load_factor_g) && GNC_EQ(density_kgm3) && GNC_EQ(mach);
    }
    case msg::Topic::ImuSample: {
      const auto &x = as<msg::ImuSample>(a), &y = as<msg::ImuSample>(b);
      return GNC_EQ(tick) && GNC_EQ(time_s) && GNC_EQ(drag_mps2) && GNC_EQ(lift_mps2);
    }
    case msg::Topic::NavEstimate: {
      const auto &x = as<msg::NavEstimate>(a), &y = as<msg::NavEstimate>(b);
      return GNC_EQ(tick) && GNC_EQ(time_s) && GNC_EQ(altitude_m) && GNC_EQ(longitude_rad) &&
             GNC_EQ(latitude_rad) && GNC_EQ(velocity_mps) && GNC_EQ(flight_path_rad) &&
             GNC_EQ(heading_rad) && GNC_EQ(bank_rad) && GNC_EQ(energy_jkg) && GNC_EQ(drag_mps2) &&
             GNC_EQ(lift_mps2) && GNC_EQ(lift_factor) && GNC_EQ(drag_factor) &&
             GNC_EQ(mass_factor) && GNC_EQ(lift_factor_var) && GNC_EQ(drag_factor_var) &&
             GNC_EQ(mass_factor_var);
    }
    case msg::Topic::ReferenceTrajectory: {
      const auto &x = as<msg::ReferenceTrajectory>(a), &y = as<msg::ReferenceTrajectory>(b);
      return GNC_EQ(seq) && GNC_EQ(computed_tick) && GNC_EQ(valid_from_tick) && GNC_EQ(valid) &&
             GNC_EQ(source) && GNC_EQ(reason) && GNC_EQ(iterations) && GNC_EQ(energy_jkg) &&
             GNC_EQ(drag_mps2) && GNC_EQ(lod_vertical) && GNC_EQ(time_s) && GNC_EQ(altitude_m) &&
             GNC_EQ(longitude_rad) && GNC_EQ(latitude_rad) && GNC_EQ(velocity_mps) &&
             GNC_EQ(flight_path_rad) && GNC_EQ(heading_rad) && GNC_EQ(bank_rad);
    }
    case msg::Topic::BankCommand: {
      const auto &x = as<msg::BankCommand>(a), &y = as<msg::BankCommand>(b);
      return GNC_EQ(tick) && GNC_EQ(time_s) && GNC_EQ(bank_cmd_rad) && GNC_EQ(lod_cmd) &&
             GNC_EQ(drag_ref_mps2) && GNC_EQ(drag_error_mps2) && GNC_EQ(ref_seq) &&
             GNC_EQ(reversals);
    }
    case msg::Topic::NodeStatus: {
      const auto &x = as<msg::NodeStatus>(a), &y = as<msg::NodeStatus>(b);
      return GNC_EQ(node) && GNC_EQ(state) && GNC_EQ(tick) && GNC_EQ(refs_published) &&
             GNC_EQ(message);
    }
    case msg::Topic::RunResult: {
      const auto &x = as<msg::RunResult>(a), &y = as<msg::RunResult>(b);
      return GNC_EQ(status) && GNC_EQ(message) && GNC_EQ(ticks) && GNC_EQ(time_s) &&
             GNC_EQ(altitude_m) && GNC_EQ(longitude_rad) && GNC_EQ(latitude_rad) &&
             GNC_EQ(velocity_mps) && GNC_EQ(dynamic_pressure_pa);
    }
  }
  return false;
}

int private_domain() {
  for (int i = 0; i < 90; ++i) {
    const int d = 10 + static_cast<int>((static_cast<unsigned>(getpid()) * 7u + i) % 90u);
    const std::string path = std::string(dds::kLeaseLockDir) + "/gnc-dds-test-domain-" + std::to_string(d) + ".lock";
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd >= 0 && flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // held until the process exits
    if (fd >= 0) close(fd);
  }
  throw std::runtime_error("no free test domain in 10..99");
}

int spawn_peer(const std::vector<std::string>& args) {
  std::vector<std::string> all{GNC_DDS_TEST_PEER};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (pid < 0) throw std::runtime_error("fork failed");
  return pid;
}

int wait_child(int pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace gnc::dds::test
