#include "gnc/bench/theta_on_guest.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>

#include "gnc/bridge/guest_image.hpp"
#include "gnc/wire/bytes.hpp"
#include "leon2_tools.hpp"

namespace gnc::bench {

namespace {

std::vector<std::uint8_t> read_all(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + f.string());
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The guest's stdin (scripts/leon2/guest_bench/main.cpp, "Input").
void write_input(const ThetaGuestInput& in, const std::filesystem::path& file) {
  std::vector<std::uint8_t> head;
  wire::Writer w(head);
  w.u32(0x47424E31u);
  w.u32(static_cast<std::uint32_t>(in.setup.size()));
  for (std::uint8_t b : in.setup) w.u8(b);
  w.f64(in.target_velocity);
  const std::uintmax_t n = std::filesystem::file_size(in.catalog_path);
  for (int i = 7; i >= 0; --i) w.u8(static_cast<std::uint8_t>(n >> (8 * i)));
  std::vector<std::uint8_t> tail;
  wire::Writer t(tail);
  t.u32(static_cast<std::uint32_t>(in.corrector_iterations));
  t.u32(in.as_flown ? 1u : 0u);
  t.u32(static_cast<std::uint32_t>(in.samples.size()));
  t.u32(static_cast<std::uint32_t>(in.samples.empty() ? 0 : in.samples.front().size()));
  for (const Eigen::VectorXd& p : in.samples)
    for (Eigen::Index j = 0; j < p.size(); ++j) t.f64(p[j]);
  std::ofstream out(file, std::ios::binary);
  const std::vector<std::uint8_t> catalog = read_all(in.catalog_path);
  out.write(reinterpret_cast<const char*>(head.data()), static_cast<std::streamsize>(head.size()));
  out.write(reinterpret_cast<const char*>(catalog.data()), static_cast<std::streamsize>(catalog.size()));
  out.write(reinterpret_cast<const char*>(tail.data()), static_cast<std::streamsize>(tail.size()));
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

ThetaGuestRun run_theta_on_guest(const ThetaGuestInput& in, bool count) {
  bridge::GuestCommand c = bridge::guest_command(bridge::GuestMode::User);
  c.image = (std::filesystem::path(bridge::guest_image_dir()) / "gnc_bench_guest_user.elf").string();
  if (!std::filesystem::exists(c.image)) throw std::runtime_error(bridge::missing_image_message(c.image));
  bridge::check_guest(c);  // qemu-sparc present
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gnc_theta_guest_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string input = (dir / "in.bin").string(), output = (dir / "out.bin").string(),
                    counts = (dir / "counts.txt").string();
  write_input(in, input);
  std::string cmd = "qemu-sparc -cpu LEON2";
  if (count) cmd += " -plugin " + detail::icount_plugin_arg(c.image, counts);
  cmd += " " + c.image + " < " + input + " > " + output;
  const int rc = std::system(cmd.c_str());
  const std::vector<std::uint8_t> out = read_all(output);
  std::vector<std::pair<double, double>> intervals;
  if (count && rc == 0) intervals = detail::counted_intervals(counts);
  std::filesystem::remove_all(dir);

  wire::Reader r(out.data(), out.size());
  if (r.u32() != 0x47425231u) throw std::runtime_error("LEON2 bench guest: no reply (exit status " + std::to_string(rc) + "): " + cmd);
  if (const std::uint32_t status = r.u32(); status != 0) {
    std::string what(r.u32(), ' ');
    for (char& ch : what) ch = static_cast<char>(r.u8());
    throw std::runtime_error("LEON2 bench guest: " + what + " (code " + std::to_string(status) + ")");
  }
  ThetaGuestRun run;
  run.catalog_bytes = std::filesystem::file_size(in.catalog_path);
  run.heap_decoded = r.u32();
  const std::uint32_t n = r.u32();
  std::size_t next = 0;
  for (std::uint32_t k = 0; k < n && r.ok(); ++k) {
    run.readings.push_back(r.u32());
    run.iterations.push_back(r.i32());
    run.valid.push_back(r.u8() != 0);  // always false with tolerance 0
    Eigen::VectorXd z(r.u32());
    for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = r.f64();
    run.z.push_back(z);
    if (count) {
      const std::size_t m = run.readings.back() + 1;
      if (next + m > intervals.size())
        throw std::runtime_error("LEON2 bench guest: " + std::to_string(intervals.size()) + " counted intervals, fewer than the clock readings imply");
      std::vector<double> ins, us;
      for (std::size_t i = next; i < next + m; ++i) {
        ins.push_back(intervals[i].first);
        us.push_back(intervals[i].second);
      }
      next += m;
      run.instructions.push_back(ins);
      run.time_us.push_back(us);
    }
  }
  run.heap_end = r.u32();
  if (!r.done() || rc != 0) throw std::runtime_error("LEON2 bench guest: malformed reply (exit status " + std::to_string(rc) + ")");
  return run;
}

std::vector<Eigen::VectorXd> theta_samples(const feedback_law::Catalog& c, int n, double relative, unsigned long long seed) {
  std::mt19937_64 rng(seed);
  const unsigned long long nd = c.dense_tau.size();
  std::vector<Eigen::VectorXd> v;
  for (int s = 0; s < n; ++s) {
    Eigen::VectorXd p = c.dense_p.col(static_cast<Eigen::Index>(rng() % nd));
    for (int j = 0; j < c.np; ++j) {
      const double u = static_cast<double>(rng() >> 11) * (2.0 / 9007199254740992.0) - 1.0;
      p[j] += u * relative * std::max(std::fabs(p[j]), 1e-2);
    }
    v.push_back(p);
  }
  return v;
}

namespace {
struct Replay {
  const std::vector<double>* intervals;
  std::size_t next = 0;
  double sum = 0.0;
};
double replay_clock(void* context) {
  auto* r = static_cast<Replay*>(context);
  if (r->next < r->intervals->size()) r->sum += (*r->intervals)[r->next];
  ++r->next;
  return r->sum;
}
}  // namespace

feedback_law::ThetaTimings replay_parts(feedback_law::Theta& theta, const Eigen::VectorXd& p,
                                        const std::vector<double>& per_interval) {
  Replay r{&per_interval};
  feedback_law::ThetaTimings t = theta.update(p, sensitivity::RealtimeClock{&replay_clock, &r}).timings;
  if (r.next + 1 != per_interval.size())
    throw std::runtime_error("replay of the guest's counts: the host update read the clock " + std::to_string(r.next) +
                             " times, the guest " + std::to_string(per_interval.size() - 1));
  return t;
}

}  // namespace gnc::bench
