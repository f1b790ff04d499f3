// The online feedback law Theta on the LEON2 guest (qemu-sparc -cpu LEON2) against the host:
// the rocket-car catalog (feedback_analysis::rocket_car_catalog) written in the fixture, samples
// as gnc bench guidance draws them, 15 corrector iterations. The guest's z equals the host's to
// 1e-9 relative; the counted instructions are positive and repeatable; the replayed parts sum
// to the update's clock span.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "gnc/bench/theta_on_guest.hpp"
#include "gnc/feedback_analysis/rocket_car_catalog.hpp"
#include "gnc/feedback_law/catalog_file.hpp"

namespace {

using namespace gnc;

class ThetaGuest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (std::system("command -v qemu-sparc >/dev/null 2>&1") != 0) return;
    catalog_ = new feedback_law::Catalog(feedback_analysis::rocket_car_catalog());
    path_ = new std::string((std::filesystem::temp_directory_path() / ("gnc_theta_guest_rc_" + std::to_string(::getpid()) + ".gncs")).string());
    feedback_law::write_catalog_file(*path_, *catalog_);
  }
  static void TearDownTestSuite() {
    if (path_) std::filesystem::remove(*path_);
    delete catalog_;
    delete path_;
    catalog_ = nullptr;
    path_ = nullptr;
  }
  void SetUp() override {
    if (!catalog_) GTEST_SKIP() << "qemu-sparc not found: install the Debian package qemu-user";
    in_.catalog_path = *path_;
    in_.samples = bench::theta_samples(*catalog_, 4);
  }
  static feedback_law::ThetaOptions fixed_work() {
    feedback_law::ThetaOptions o;
    o.realtime.tolerance = 0.0;
    o.realtime.check_contraction = false;
    o.realtime.check_defects = false;
    o.realtime.max_iterations = 16;
    return o;
  }
  static feedback_law::Catalog* catalog_;
  static std::string* path_;
  bench::ThetaGuestInput in_;
};
feedback_law::Catalog* ThetaGuest::catalog_ = nullptr;
std::string* ThetaGuest::path_ = nullptr;

TEST_F(ThetaGuest, GuestResultEqualsHostAndCountsRepeat) {
  const bench::ThetaGuestRun a = bench::run_theta_on_guest(in_, true);
  const auto g = feedback_analysis::rocket_car_constraints(*catalog_);
  feedback_law::Theta theta(*catalog_, g, fixed_work());
  ASSERT_EQ(a.z.size(), in_.samples.size());
  for (std::size_t k = 0; k < in_.samples.size(); ++k) {
    const feedback_law::ThetaResult& r = theta.update(in_.samples[k]);
    EXPECT_EQ(a.iterations[k], 15);
    EXPECT_EQ(a.iterations[k], r.iterations);
    ASSERT_EQ(a.z[k].size(), r.z().size());
    const double scale = std::max(1.0, r.z().cwiseAbs().maxCoeff());
    EXPECT_LE((a.z[k] - r.z()).cwiseAbs().maxCoeff(), 1e-9 * scale) << "sample " << k;
    // Counted: every interval positive (at least the markers' own instructions).
    ASSERT_EQ(a.instructions[k].size(), a.readings[k] + 1u);
    for (double n : a.instructions[k]) EXPECT_GT(n, 0.0);
    // Replayed parts: the five Table 6.6 parts are inside the update's clock span.
    const feedback_law::ThetaTimings t = bench::replay_parts(theta, in_.samples[k], a.instructions[k]);
    double span = 0.0;
    for (std::size_t i = 1; i + 1 < a.instructions[k].size(); ++i) span += a.instructions[k][i];
    EXPECT_DOUBLE_EQ(t.total, span);
    EXPECT_GT(t.constraints, 0.0);
    EXPECT_GT(t.q_step, 0.0);
    EXPECT_LE(t.nearest_search + t.interpolation + t.p_step + t.q_step + t.constraints, t.total);
  }
  EXPECT_GT(a.heap_decoded, 0u);
  EXPECT_GE(a.heap_end, a.heap_decoded);
  const bench::ThetaGuestRun b = bench::run_theta_on_guest(in_, true);
  EXPECT_EQ(a.instructions, b.instructions);  // exact and repeatable
  EXPECT_EQ(a.time_us, b.time_us);
}

TEST_F(ThetaGuest, ReplayRefusesAnotherCodePath) {
  const auto g = feedback_analysis::rocket_car_constraints(*catalog_);
  feedback_law::Theta theta(*catalog_, g, fixed_work());
  EXPECT_THROW(bench::replay_parts(theta, in_.samples[0], std::vector<double>(3, 1.0)), std::runtime_error);
}

TEST_F(ThetaGuest, CorruptCatalogNamedByTheGuest) {
  const std::string bad = *path_ + ".bad";
  std::filesystem::copy_file(*path_, bad, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(bad, std::filesystem::file_size(bad) - 100);
  in_.catalog_path = bad;
  try {
    bench::run_theta_on_guest(in_, false);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("catalog"), std::string::npos) << e.what();
  }
  std::filesystem::remove(bad);
}

}  // namespace
