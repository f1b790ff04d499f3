// The intruder process of the intrusion tests (gnc_security_intruder, intruder_main.cpp):
// started before the run it attacks, stopped (SIGTERM) after it; its report is parsed.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gnc::security::test {

class Intruder {
 public:
  // args after DOMAIN SECONDS: ATTACKS and the identity ("plain", "keystore DIR NAME", ...).
  Intruder(int domain, const std::vector<std::string>& args, double seconds = 120.0);
  ~Intruder();  // stops it if still running
  // Stops it and returns its report (null JSON if it printed none).
  nlohmann::json stop();

 private:
  int pid_ = -1;
  std::string out_;
};

}  // namespace gnc::security::test
