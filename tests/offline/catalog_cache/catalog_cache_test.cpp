// Catalog cache (catalog_cache.hpp): the key depends on what the catalog depends on and on
// nothing else; the cache folder; a named catalog is used as it is; an `auto` catalog already in
// the cache is not prepared again, and the resolving loader hands it on.
#include "gnc/catalog_cache/catalog_cache.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "gnc/scenario/load.hpp"

namespace gnc::catalog_cache {
namespace {

namespace fs = std::filesystem;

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

TEST(CatalogCache, AutoCatalogInTheCacheIsNotPreparedAgain) {
  TempCache cache;
  const scenario::Scenario s = parsed("guidance: {trajectory_update: {mode: sensitivity}}\n");
  const fs::path file = cache.dir / ("catalog-" + cache_key(s) + ".gnccat");
  fs::create_directories(cache.dir);
  std::ofstream(file) << "not a catalog";
  EXPECT_EQ(resolve_catalog(s), file);  // returns at once: no preparation (that takes minutes)
  EXPECT_EQ(resolve_catalog_file(s), file.string());
}

TEST(CatalogCache, ResolvedScenarioNamesTheCacheFile) {
  TempCache cache;
  const fs::path yaml = cache.dir / "s.yaml";
  fs::create_directories(cache.dir);
  std::ofstream(yaml) << "guidance: {trajectory_update: {mode: sensitivity}}\n";
  const fs::path file = cache.dir / ("catalog-" + cache_key(parsed("guidance: {trajectory_update: {mode: sensitivity}}\n")) + ".gnccat");
  std::ofstream(file) << "not a catalog";
  EXPECT_EQ(load_resolved_scenario(yaml.string(), nullptr).guidance.trajectory_update.catalog, file.string());
  // A mode that reads no catalog keeps `auto` (nothing is prepared for it).
  std::ofstream(yaml) << "guidance: {trajectory_update: {mode: fixed}}\n";
  EXPECT_EQ(load_resolved_scenario(yaml.string(), nullptr).guidance.trajectory_update.catalog, "auto");
}

}  // namespace
}  // namespace gnc::catalog_cache
