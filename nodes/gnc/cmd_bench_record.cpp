// gnc bench record [--topics N] [--rate-hz R] [--duration-s S] [--compression none|lz4|zstd|all] [--keep DIR]
//                  [--progress-s S] [--runs N] [--stall-at-s T --stall-s D]
// The recorder load test over DDS (libs/tools/replay record_load_test.hpp): N topics at R Hz for S s,
// recorded by `gnc record` in another process; prints progress while it runs, then per run and codec
// the published and recorded counts, the offered, written and recorded rates, how far behind the
// recorder was when the publisher stopped, percentiles of the delay from the writer to the
// recorder, the recorder's peak memory and the file size, and how many runs kept up.
// --stall-at-s/--stall-s stop the recorder process for a moment while the publisher writes.
// Exit codes: 0 every published sample recorded, 1 samples lost or the test failed, 2 bad usage.
#include <CLI/CLI.hpp>
#include <stdlib.h>

#include <filesystem>
#include <iostream>
#include <map>

#include "gnc/replay/record_load_test.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {

gnc::cli::Registrar reg{"bench record", [](CLI::App& app, int& rc) {
  CLI::App* bench = gnc::cli::group(app, "bench", "Print performance figures");
  struct Opts {
    gnc::replay::LoadTestOptions test;
    std::string compression = "all";
    std::string keep;
    int runs = 1;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* c = bench->add_subcommand("record", "Recorder load test and throughput over DDS (none, lz4, zstd)");
  c->add_option("--topics", o->test.topics, "Topics (default 20)")->check(CLI::Range(1, 200));
  c->add_option("--rate-hz", o->test.rate_hz, "Samples per second per topic (default 1000; 0: as fast as possible)")
      ->check(CLI::Range(0.0, 1e6));
  c->add_option("--duration-s", o->test.duration_s, "Publishing time per codec (default 60)")->check(CLI::Range(0.1, 3600.0));
  c->add_option("--compression", o->compression, "none, lz4, zstd or all (default)")
      ->check(CLI::IsMember({"none", "lz4", "zstd", "all"}));
  c->add_option("--keep", o->keep, "Keep the recordings in this folder");
  c->add_option("--progress-s", o->test.progress_s, "Print a progress line this often (0: none)")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  c->add_option("--runs", o->runs,
                "Runs of every codec (default 1), one row each, then \"K of N kept up\": a run kept up when every "
                "published sample is in the file and its recorded rate is within 0.5 % of the offered one")
      ->check(CLI::Range(1, 1000));
  c->add_option("--stall-at-s", o->test.stall_at_s, "Stop the recorder process (SIGSTOP) this long after the first write ...")
      ->check(CLI::Range(0.0, 3600.0));
  c->add_option("--stall-s", o->test.stall_s, "... for this long, then continue it (default 0: never stopped)")
      ->check(CLI::Range(0.0, 3600.0));
  c->callback([o, &rc] {
    const std::map<std::string, gnc::mcap::Compression> codecs = {
        {"none", gnc::mcap::Compression::None}, {"lz4", gnc::mcap::Compression::Lz4}, {"zstd", gnc::mcap::Compression::Zstd}};
    std::error_code ec;
    o->test.gnc_bin = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    std::string tmp;
    if (o->keep.empty()) {
      tmp = (std::filesystem::temp_directory_path() / "gnc_bench_record_XXXXXX").string();
      if (!::mkdtemp(tmp.data())) {
        std::cerr << "bench record: cannot create a temporary folder\n";
        rc = gnc::cli::kRunFailed;
        return;
      }
    }
    if (!o->keep.empty()) std::filesystem::create_directories(o->keep, ec);
    o->test.out_dir = o->keep.empty() ? tmp : o->keep;
    o->test.keep = !o->keep.empty();
    rc = gnc::cli::run_verb("bench record", [&] {
      gnc::replay::check(o->test);
      std::vector<gnc::replay::LoadTestResult> results;
      for (int run = 1; run <= o->runs; ++run)
        for (const auto& name : {"none", "lz4", "zstd"}) {
          if (o->compression != "all" && o->compression != name) continue;
          o->test.compression = codecs.at(name);
          if (o->runs > 1) std::cout << "run " << run << " of " << o->runs << ": ";
          std::cout << "recording " << name << " ..." << std::endl;
          results.push_back(gnc::replay::run_load_test(o->test, &std::cout));
        }
      std::cout << gnc::replay::load_test_text(o->test, results, o->runs);
      for (const auto& r : results)
        if (!r.complete()) return gnc::cli::kRunFailed;
      return gnc::cli::kSuccess;
    });
    if (!tmp.empty()) std::filesystem::remove_all(tmp, ec);
  });
}};

}  // namespace
