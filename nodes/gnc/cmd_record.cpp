// gnc record --domain D [--topics T...] [--regex R] --out FILE.mcap [--compression none|lz4|zstd]
//            [--scenario S.yaml] [--extra-topic NAME=TYPE ...] [--chunk-s S] [--chunk-messages N]
//            [--progress-s S] [--keystore DIR [--identity NAME]]
// Records the project topics of DDS domain D to an MCAP file until SIGINT or SIGTERM, then
// finalises the file (FILE.mcap.tmp renamed to FILE.mcap) and prints the per-topic counts.
// --scenario stores the resolved scenario of the recorded run (metadata "gnc.scenario"), which
// `gnc replay --drive` uses. --extra-topic records a topic outside the project's eight that
// carries a project type, e.g. gnc/load/00=gnc/imu (gnc bench record uses it).
// --keystore joins a secured run (transport.security: DIR) with the keystore's identity NAME
// (default recorder: it may read every topic and write none, docs/security.md).
// Exit codes: 0 file finalised, 1 recording failed (file or DDS error), 2 bad usage.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "gnc/catalog_cache/catalog_cache.hpp"
#include "gnc/dds/dds_config.hpp"
#include "gnc/launch/launch_security.hpp"
#include "gnc/recorder/recorder.hpp"
#include "gnc/recorder/topic_selection.hpp"
#include "gnc/scenario/dump.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal = sig; }

struct RecordArgs {
  int domain = -1;
  std::vector<std::string> topics;
  std::string regex;
  std::string out;
  std::string scenario;
  std::vector<std::string> extra_topics;
  gnc::mcap::Compression compression = gnc::mcap::Compression::Zstd;
  gnc::mcap::ChunkLimits chunk;
  double progress_s = 0.0;
  std::string keystore;
  std::string identity = gnc::launch::kRecorderIdentity;
};

std::string progress_text(const gnc::recorder::RecorderProgress& p) {
  return std::to_string(p.written) + " messages in " + std::to_string(p.chunks) + " chunks, " + std::to_string(p.lost) +
         " lost, " + std::to_string(p.matched) + " writers matched";
}

// This process's peak resident memory in KiB since its exec (VmHWM; 0 when unknown). wait4's
// ru_maxrss of a child also counts the image of its parent that fork copied before the exec.
long peak_resident_kib() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return 0;
}

int run_record(const RecordArgs& a) {
  gnc::recorder::RecorderOptions o;
  gnc::cli::input([&] {
    o.dds.domain_id = a.domain;
    gnc::dds::validate(o.dds);
    o.topics = gnc::recorder::select_topics(a.topics, a.regex);
    for (const std::string& e : a.extra_topics) o.extra_topics.push_back(gnc::recorder::parse_named_topic(e));
    if (!a.keystore.empty()) {
      gnc::security::Grant needed{a.identity, {}, {}};
      for (gnc::msg::Topic t : o.topics) needed.subscribe.push_back(gnc::msg::topic_name(t));
      for (const auto& e : o.extra_topics) needed.subscribe.push_back(e.name);
      gnc::launch::check_grant(gnc::security::read_keystore(a.keystore), a.keystore, needed, a.domain);
      o.dds.security = gnc::security::identity_files(a.keystore, a.identity);
    }
    if (!a.scenario.empty())
      o.metadata.push_back(gnc::recorder::scenario_metadata(gnc::scenario::dump_scenario(gnc::catalog_cache::load_resolved_scenario(a.scenario, &std::cerr))));
  });
  o.out_path = a.out;
  o.compression = a.compression;
  o.chunk = a.chunk;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  gnc::recorder::Recorder r(o);
  r.start();
  std::cerr << "gnc record: recording " << o.topics.size() << " topics of domain " << a.domain << " to " << a.out
            << " (SIGINT or SIGTERM ends)\n";
  // A write error (full disk) ends the recording at once: stop() reports it.
  const auto t0 = std::chrono::steady_clock::now();
  auto next = t0 + std::chrono::duration<double>(a.progress_s);
  while (!g_signal && !r.failed()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (a.progress_s > 0 && std::chrono::steady_clock::now() >= next) {
      next += std::chrono::duration<double>(a.progress_s);
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char when[32];
      std::snprintf(when, sizeof when, a.progress_s < 1 ? "%.2f" : "%.0f", t);
      std::cerr << "gnc record: " << when << " s: " << progress_text(r.progress()) << std::endl;
    }
  }
  const gnc::recorder::TopicCounts c = r.stop();
  std::uint64_t total = 0;
  for (auto n : c) total += n;
  for (auto n : r.extra_counts()) total += n;
  std::cout << "recorded " << total << " messages to " << a.out << " (stopped by " << ::strsignal(g_signal) << ")\n"
            << "  " << gnc::recorder::counts_text(c, o.topics) << '\n';
  for (std::size_t i = 0; i < o.extra_topics.size(); ++i)
    std::cout << "  " << o.extra_topics[i].name << " " << r.extra_counts()[i] << '\n';
  if (r.progress().lost > 0)
    std::cout << "  lost " << r.progress().lost << " samples: the writing thread fell behind its readers\n";
  std::cout << "  peak resident memory " << peak_resident_kib() << " KiB\n";
  return gnc::cli::kSuccess;
}

gnc::cli::Registrar reg{"record", [](CLI::App& app, int& rc) {
  auto args = std::make_shared<RecordArgs>();
  CLI::App* c = app.add_subcommand("record", "Record the project topics of a DDS domain to MCAP until SIGINT/SIGTERM");
  c->add_option("--domain", args->domain, "DDS domain id")->required();
  c->add_option("--topics", args->topics, "Topic names to record, e.g. gnc/tick (default: all)");
  c->add_option("--regex", args->regex, "Also record the topics whose name matches this regex");
  c->add_option("--scenario", args->scenario, "Store this resolved scenario in the file (for gnc replay --drive)");
  c->add_option("--extra-topic", args->extra_topics, "Also record topic NAME of project type TYPE: NAME=TYPE");
  c->add_option("--out", args->out, "Output file (written as FILE.tmp until finalised)")->required();
  c->add_option("--keystore", args->keystore, "Join a secured run with an identity of this keystore (gnc security init)");
  c->add_option("--identity", args->identity, "The keystore identity to join with (default recorder)");
  const std::map<std::string, gnc::mcap::Compression> codecs{
      {"none", gnc::mcap::Compression::None}, {"lz4", gnc::mcap::Compression::Lz4}, {"zstd", gnc::mcap::Compression::Zstd}};
  c->add_option("--compression", args->compression, "Chunk compression (default zstd)")
      ->transform(CLI::CheckedTransformer(codecs, CLI::ignore_case));
  c->add_option("--chunk-s", args->chunk.seconds,
                 "Close a chunk when it is this old: a kill loses at most this much (0: no limit)")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  c->add_option("--chunk-messages", args->chunk.messages,
                "Close a chunk after this many messages (0: no limit)")
      ->capture_default_str();
  c->add_option("--progress-s", args->progress_s, "Print the messages written so far this often (0: never)")
      ->check(CLI::Range(0.0, 3600.0));
  c->callback([args, &rc] { rc = gnc::cli::run_verb("gnc record", [&] { return run_record(*args); }); });
}};

}  // namespace
