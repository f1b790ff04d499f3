// gnc security init DIR [--domains FIRST-LAST] [--days N]
//   creates a lasting DDS-Security keystore in DIR (new or empty folder): a CA and one identity
//   per role a launch may need (environment, navigation, trajectory_update, drag_tracking,
//   bridge, recorder, replay), permissions derived from the topic table (docs/security.md).
//   Use it with transport.security: DIR in a scenario, gnc record/replay --keystore DIR.
// gnc security show DIR
//   lists the keystore's domains, validity and what each identity may publish and subscribe to.
// Exit codes: 0 done, 1 the keystore could not be written, 2 bad usage or not a keystore.
#include <CLI/CLI.hpp>

#include <ctime>
#include <iostream>
#include <memory>
#include <regex>

#include "gnc/launch/launch_security.hpp"
#include "gnc/security/keystore.hpp"
#include "registry.hpp"

namespace {

struct SecurityArgs {
  std::string dir;
  std::string domains = "0-232";
  int days = 365;
};

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
  return s.empty() ? "-" : s;
}

int run_init(const SecurityArgs& a) {
  gnc::security::KeystoreOptions o;
  std::smatch m;
  const std::regex range("([0-9]{1,3})(?:-([0-9]{1,3}))?");
  if (!std::regex_match(a.domains, m, range)) {
    std::cerr << "gnc security init: --domains '" << a.domains << "': expected FIRST-LAST or ID, e.g. 0-232\n";
    return 2;
  }
  o.domains.first = std::stoi(m[1]);
  o.domains.last = m[2].matched ? std::stoi(m[2]) : o.domains.first;
  o.days = a.days;
  o.grants = gnc::launch::standard_grants();
  try {
    gnc::security::create_keystore(a.dir, o);
  } catch (const std::invalid_argument& e) {
    std::cerr << "gnc security init: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gnc security init: " << e.what() << '\n';
    return 1;
  }
  std::cout << "created keystore " << a.dir << ": CA and " << o.grants.size() << " identities (";
  for (std::size_t i = 0; i < o.grants.size(); ++i) std::cout << (i ? ", " : "") << o.grants[i].identity;
  std::cout << ") for domains " << o.domains.first << ".." << o.domains.last << ", valid " << o.days << " days\n"
            << "  use: transport.security: " << a.dir << "   (files 0600; ca.key.pem signs new identities: keep it safe)\n";
  return 0;
}

int run_show(const SecurityArgs& a) {
  try {
    const gnc::security::KeystoreInfo k = gnc::security::read_keystore(a.dir);
    const std::time_t t = static_cast<std::time_t>(k.not_after);
    char until[32];
    std::strftime(until, sizeof until, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
    std::cout << "keystore " << a.dir << " (" << gnc::security::to_string(k.kind) << "): domains " << k.domains.first
              << ".." << k.domains.last << ", valid until " << until << "\n";
    for (const gnc::security::Grant& g : k.grants)
      std::cout << "  " << g.identity << "\n    publish    " << list(g.publish) << "\n    subscribe  "
                << list(g.subscribe) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "gnc security show: " << e.what() << '\n';
    return 2;
  }
}

gnc::cli::Registrar reg{"security", [](CLI::App& app, int& rc) {
  auto a = std::make_shared<SecurityArgs>();
  CLI::App* sec = app.add_subcommand("security", "DDS-Security keystores for distributed runs");
  sec->require_subcommand(1);
  CLI::App* init = sec->add_subcommand("init", "Create a lasting keystore: a CA and an identity per role");
  init->add_option("dir", a->dir, "New (or empty) keystore folder")->required();
  init->add_option("--domains", a->domains, "DDS domain ids the identities may join: FIRST-LAST (default 0-232)");
  init->add_option("--days", a->days, "Validity of the certificates and permissions, days (default 365)")
      ->check(CLI::Range(1, 3650));
  init->callback([a, &rc] { rc = run_init(*a); });
  CLI::App* show = sec->add_subcommand("show", "List a keystore's identities and what each may do");
  show->add_option("dir", a->dir, "Keystore folder")->required();
  show->callback([a, &rc] { rc = run_show(*a); });
}};

}  // namespace
