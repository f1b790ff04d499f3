// Catalog cache (catalog_cache.hpp): the key depends on what the catalog depends on and on
// nothing else; the cache folder; a named catalog is used as it is; an `auto` catalog already in
// the cache is checked and not prepared again, a cached one that fails its check is moved aside
// and prepared again (the same bytes), and the resolving loader hands it on.
#include "gnc/catalog_cache/catalog_cache.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>

#include "gnc/entry_ocp/preparation.hpp"
#include "gnc/entry_ocp/preparation_report.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "gnc/nodes/entry_problem_factory.hpp"
#include "gnc/nodes/shared_catalog.hpp"
#include "gnc/scenario/load.hpp"

namespace gnc::catalog_cache {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

scenario::Scenario parsed(const std::string& yaml) { return scenario::parse_scenario(yaml, "t.yaml", "."); }

// Sets GNC_CACHE_DIR to a fresh folder for the test and restores the environment after it.
struct TempCache {
  TempCache() : dir(fs::temp_directory_path() / ("gnc_cache_test_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    if (const char* old = std::getenv("GNC_CACHE_DIR")) saved = old, had = true;
    ::setenv("GNC_CACHE_DIR", dir.c_str(), 1);
  }
  ~TempCache() {
    if (had) ::setenv("GNC_CACHE_DIR", saved.c_str(), 1);
    else ::unsetenv("GNC_CACHE_DIR");
    fs::remove_all(dir);
  }
  fs::path dir;
  std::string saved;
  bool had = false;
};

TEST(CatalogCache, KeyFollowsTheProblemOnly) {
  const std::string base = cache_key(parsed(""));
  EXPECT_EQ(base.size(), 16u);
  // Case dispersions, noise, seed and guidance settings do not change the problem.
  EXPECT_EQ(cache_key(parsed("seed: 7\nperturbations: {flight_path_deg: 0.5, mass_kg: 10}\n"
                                     "atmosphere: {variant: cold_clear}\naerodynamics: {cd_scale: 1.1}\n"
                                     "imu: {drag_noise_mps2: 0.01}\nwind: {model: constant, north_mps: 20}\n"
                                     "guidance: {trajectory_update: {mode: sensitivity, period_s: 5}}\n")),
            base);
  // The entry, the target, the vehicle do.
  EXPECT_NE(cache_key(parsed("entry: {flight_path_deg: -14.0}\n")), base);
  EXPECT_NE(cache_key(parsed("target: {longitude_deg: 11.2}\n")), base);
  EXPECT_NE(cache_key(parsed("target: {velocity_mps: 440}\n")), base);
  EXPECT_NE(cache_key(parsed("vehicle: {mass_kg: 1000}\n")), base);
  // The planet model does; its default, written or not, is the key of the catalogs before the option.
  EXPECT_EQ(cache_key(parsed("guidance: {trajectory_update: {catalog_planet: non_rotating}}\n")), base);
  const std::string rotating = cache_key(parsed("guidance: {trajectory_update: {catalog_planet: rotating}}\n"));
  const std::string j2 = cache_key(parsed("guidance: {trajectory_update: {catalog_planet: rotating_j2}}\n"));
  EXPECT_NE(rotating, base);
  EXPECT_NE(j2, base);
  EXPECT_NE(j2, rotating);
}

TEST(CatalogCache, FolderComesFromTheEnvironment) {
  TempCache cache;
  EXPECT_EQ(cache_dir(), cache.dir);
}

TEST(CatalogCache, NamedCatalogIsUsedAsGiven) {
  scenario::Scenario s = parsed("");
  s.guidance.trajectory_update.catalog = "/some/where/c.gnccat";
  EXPECT_EQ(resolve_catalog(s), fs::path("/some/where/c.gnccat"));
}

// A small preparation (seconds, not minutes): the cache key follows the options.
entry_ocp::PrepareOptions tiny() {
  entry_ocp::PrepareOptions o;
  o.grid.points = 11;
  o.grid.arcs = 2;
  o.refine_passes = 0;
  o.references = 2;
  o.jobs = 1;
  return o;
}

TEST(CatalogCache, AutoCatalogIsPreparedOnceAndABadOneIsMovedAsideAndPreparedAgain) {
  TempCache cache;
  const scenario::Scenario s = parsed("guidance: {trajectory_update: {mode: sensitivity}}\n");
  EXPECT_NE(cache_key(s, tiny()), cache_key(s));
  const fs::path file = cache.dir / ("catalog-" + cache_key(s, tiny()) + ".gnccat");
  std::ostringstream log;
  EXPECT_EQ(resolve_catalog(s, &log, tiny()), file);
  EXPECT_NE(log.str().find("preparing the sensitivity catalog " + file.string()), std::string::npos) << log.str();
  ASSERT_GT(fs::file_size(file), 1000u);
  const std::string prepared = slurp(file);
  std::ostringstream again;
  EXPECT_EQ(resolve_catalog(s, &again, tiny()), file);
  EXPECT_TRUE(again.str().empty()) << again.str();  // checked and used as it is
  // A cached file with a right CRC but a NaN, and a file that is no catalog: each is moved aside
  // (kept, not deleted) and the catalog prepared again.
  feedback_law::Catalog c = feedback_law::read_catalog_file(file);
  c.references[1].data.z0[3] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::uint8_t> bytes = feedback_law::encode(c);
  const std::string nan_bytes(bytes.begin(), bytes.end());
  for (const std::string& bad : {nan_bytes, std::string("not a catalog")}) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bad;
    std::ostringstream moved;
    EXPECT_EQ(resolve_catalog(s, &moved, tiny()), file);
    EXPECT_NE(moved.str().find("fails its check"), std::string::npos) << moved.str();
    EXPECT_NE(moved.str().find("preparing the sensitivity catalog"), std::string::npos) << moved.str();
    EXPECT_EQ(nodes::catalog_mismatch(feedback_law::read_catalog_file(file), s), "");  // prepared again
  }
  fs::path first = file, second = file;
  first += ".rejected-1";
  second += ".rejected-2";
  EXPECT_EQ(slurp(first), nan_bytes);
  EXPECT_EQ(slurp(second), "not a catalog");
  // Each preparation wrote the same bytes: the catalog holds no wall time (docs/entry_ocp.md).
  EXPECT_TRUE(slurp(file) == prepared) << "a preparation of the same problem wrote other bytes";
}

// The catalog of the rotating planet (catalog_planet rotating_j2): prepared on that model (its
// problem identifier says so, and its nominal differs from the thesis form's), in its own cache
// file; a catalog of one model is refused for a scenario of the other, with the key named. The
// default, written or not, prepares the same bytes as before the option (problem identifier
// without suffix).
TEST(CatalogCache, EachPlanetModelHasItsOwnCatalogAndTheOtherIsRefused) {
  TempCache cache;
  const scenario::Scenario flat = parsed("guidance: {trajectory_update: {mode: sensitivity}}\n");
  const scenario::Scenario named_flat =
      parsed("guidance: {trajectory_update: {mode: sensitivity, catalog_planet: non_rotating}}\n");
  const scenario::Scenario rot = parsed("guidance: {trajectory_update: {mode: sensitivity, catalog_planet: rotating_j2}}\n");
  entry_ocp::PrepareOptions o = tiny();
  o.tnom_end = 0.7;  // on this coarse grid the rotating sub-problem at tau 0.8 needs more iterations
  const fs::path flat_file = resolve_catalog(flat, nullptr, o);
  const fs::path rot_file = resolve_catalog(rot, nullptr, o);
  EXPECT_NE(flat_file, rot_file);
  feedback_law::Catalog a = feedback_law::read_catalog_file(flat_file);
  feedback_law::Catalog b = feedback_law::read_catalog_file(rot_file);
  EXPECT_EQ(a.problem, "mars_entry/time/multiple-shooting/11x2");
  EXPECT_EQ(b.problem, "mars_entry/time/multiple-shooting/11x2/rotating_j2");
  EXPECT_EQ(nodes::catalog_mismatch(a, flat), "");
  EXPECT_EQ(nodes::catalog_mismatch(b, rot), "");
  const std::string refused = nodes::catalog_mismatch(a, rot);
  EXPECT_NE(refused.find("prepared on the non_rotating planet, the scenario plans on the rotating_j2 one "
                         "(guidance.trajectory_update.catalog_planet)"),
            std::string::npos)
      << refused;
  EXPECT_NE(nodes::catalog_mismatch(b, flat).find("prepared on the rotating_j2 planet"), std::string::npos);
  // Another model, another optimum: the nominal durations differ.
  EXPECT_GT(std::fabs(a.nominal_duration - b.nominal_duration), 0.1);
  // The default written out prepares the same bytes, its metadata included.
  const entry::TimeProblem problem = nodes::make_entry_problem(named_flat);
  const Eigen::VectorXd p0 = nodes::nominal_entry_parameters(named_flat);
  entry_ocp::Preparation prep = entry_ocp::prepare(problem, p0, o, nullptr);
  prep.catalog.metadata = entry_ocp::metadata_json(problem, p0, prep, o);
  EXPECT_TRUE(feedback_law::encode(a) == feedback_law::encode(prep.catalog));
}

TEST(CatalogCache, ResolvedScenarioNamesTheCheckedCacheFile) {
  TempCache cache;
  const fs::path yaml = cache.dir / "s.yaml";
  const scenario::Scenario s = parsed("guidance: {trajectory_update: {mode: sensitivity}}\n");
  // The small catalog fits the problem as the default preparation's does (same layout and
  // nominal parameters): in the default key's place, it passes the check without a preparation.
  const fs::path file = cache.dir / ("catalog-" + cache_key(s) + ".gnccat");
  fs::copy_file(resolve_catalog(s, nullptr, tiny()), file);
  std::ofstream(yaml) << "guidance: {trajectory_update: {mode: sensitivity}}\n";
  EXPECT_EQ(load_resolved_scenario(yaml.string(), nullptr).guidance.trajectory_update.catalog, file.string());
  // A mode that reads no catalog keeps `auto` (nothing is prepared for it).
  std::ofstream(yaml) << "guidance: {trajectory_update: {mode: fixed}}\n";
  EXPECT_EQ(load_resolved_scenario(yaml.string(), nullptr).guidance.trajectory_update.catalog, "auto");
}

}  // namespace
}  // namespace gnc::catalog_cache
