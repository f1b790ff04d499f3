// gnc_security_intruder: a hostile participant on a run's domain, for the intrusion tests.
//   gnc_security_intruder DOMAIN SECONDS ATTACKS [IDENTITY...]
//     ATTACKS  comma list of: bank   (on every Tick k it sees, and blindly for k = 0.., writes a
//                                     BankCommand for tick k with a 60 deg bank)
//                             status (writes NodeStatus{navigation, Failed} every 50 ms)
//                             read   (reads every topic it may but the two it writes)
//     IDENTITY plain                              no DDS-Security at all
//              keystore DIR NAME                  identity NAME of keystore DIR
//              forged DIR NAME FORGED_DIR         NAME's certificate and key from DIR, with the
//                                                 permissions of identity NAME of FORGED_DIR
//                                                 (signed by another CA, permitting everything)
// Runs until SECONDS have passed or SIGTERM, then prints one JSON line on stdout:
//   {"guid_prefix", "refused_endpoints": [topic...], "written", "read", "matched_readers"}
// (matched_readers: the most remote readers its writers ever had). Exit 0, or 2 on bad usage.
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gnc/dds/dds_bus.hpp"
#include "gnc/security/keystore.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_term(int) { g_stop = 1; }

bool has(const std::string& list, const std::string& word) {
  return ("," + list + ",").find("," + word + ",") != std::string::npos;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gnc;
  if (argc < 5) {
    std::cerr << "usage: " << argv[0] << " DOMAIN SECONDS ATTACKS plain|keystore DIR NAME|forged DIR NAME FORGED\n";
    return 2;
  }
  std::signal(SIGTERM, on_term);
  dds::DdsConfig cfg;
  cfg.domain_id = std::atoi(argv[1]);
  cfg.timeout_s = 2.0;
  const double seconds = std::atof(argv[2]);
  const std::string attacks = argv[3], kind = argv[4];
  if (kind == "keystore" && argc == 7) {
    cfg.security = security::identity_files(argv[5], argv[6]);
  } else if (kind == "forged" && argc == 8) {
    cfg.security = security::identity_files(argv[5], argv[6]);
    const dds::SecurityFiles forged = security::identity_files(argv[7], argv[6]);
    cfg.security->permissions_ca = forged.ca;
    cfg.security->governance = forged.governance;
    cfg.security->permissions = forged.permissions;
  } else if (kind != "plain") {
    std::cerr << "unknown identity " << kind << "\n";
    return 2;
  }
  nlohmann::json report;
  report["refused_endpoints"] = nlohmann::json::array();
  std::uint64_t written = 0, read = 0;
  int matched = 0;
  {
    dds::DdsBus bus(cfg, "intruder");
    report["guid_prefix"] = bus.guid_prefix();
    auto try_endpoint = [&](msg::Topic t, auto&& make) {
      try {
        make();
        return true;
      } catch (const std::exception&) {
        report["refused_endpoints"].push_back(msg::topic_name(t));
        return false;
      }
    };
    std::uint32_t seen_tick = 0;
    bool tick_seen = false;
    // Samples of other participants only (its own writes are delivered to it locally).
    if (has(attacks, "read"))
      for (int i = 0; i < msg::kTopicCount; ++i) {
        const auto t = static_cast<msg::Topic>(i);
        if (t == msg::Topic::BankCommand || t == msg::Topic::NodeStatus) continue;
        try_endpoint(t, [&] { bus.subscribe(t, [&](const msg::Message&) { ++read; }); });
      }
    const bool bank = has(attacks, "bank") && try_endpoint(msg::Topic::BankCommand, [&] { bus.advertise(msg::Topic::BankCommand); });
    if (bank)
      try_endpoint(msg::Topic::Tick, [&] {
        bus.subscribe(msg::Topic::Tick, [&](const msg::Message& m) {
          seen_tick = std::get<msg::Tick>(m).tick_number;
          tick_seen = true;
        });
      });
    const bool status = has(attacks, "status") && try_endpoint(msg::Topic::NodeStatus, [&] { bus.advertise(msg::Topic::NodeStatus); });
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::uint32_t blind = 0;
    auto next_status = std::chrono::steady_clock::now();
    while (!g_stop && std::chrono::steady_clock::now() < end) {
      tick_seen = false;
      while (bus.poll(0.0)) {
      }
      try {
        if (bank) {
          msg::BankCommand c{};
          c.bank_cmd_rad = 60.0 * M_PI / 180.0;
          c.tick = tick_seen ? seen_tick : blind++ % 4000;
          bus.publish(c);
          ++written;
          matched = std::max(matched, bus.matched_readers(msg::Topic::BankCommand));
        }
        if (status && std::chrono::steady_clock::now() >= next_status) {
          bus.publish(msg::NodeStatus{msg::NodeId::Navigation, msg::NodeState::Failed, 0, 0, "forged by an intruder"});
          ++written;
          matched = std::max(matched, bus.matched_readers(msg::Topic::NodeStatus));
          next_status += std::chrono::milliseconds(50);
        }
      } catch (const std::exception&) {  // a blocked write: keep attacking
      }
      bus.poll(0.001);
    }
  }
  report["written"] = written;
  report["read"] = read;
  report["matched_readers"] = matched;
  std::cout << report.dump() << std::endl;
  return 0;
}
