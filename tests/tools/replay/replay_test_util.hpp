// Helpers of the replay tests: temporary folders and recordings of in-process runs of a
// scenario (with the resolved scenario stored as metadata, as the recorder does).
#pragma once

#include <string>
#include <vector>

#include "gnc/replay/recording.hpp"

namespace gnc_test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string scenario_file(const std::string& name);  // scenarios/NAME.yaml of the source tree

// Runs scenarios/NAME.yaml in process with `overrides` and records every topic to `out`.
void record_in_process(const std::string& name, const std::vector<std::string>& overrides, const std::string& out);

// The first tick at which the samples of `topic` from node `node` differ between two
// recordings (serialised bytes compared), -2 when they agree.
long first_differing_tick(const gnc::replay::Recording& a, const gnc::replay::Recording& b, gnc::msg::Topic topic);

}  // namespace gnc_test
