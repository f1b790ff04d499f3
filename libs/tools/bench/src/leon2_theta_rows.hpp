// The online-update rows of gnc bench leon2 (Table 6.6): Theta on the guest with counting,
// parts by replay (theta_on_guest.hpp), host time in thread CPU time.
#pragma once

#include <string>
#include <vector>

#include "gnc/bench/leon2_benchmark.hpp"

namespace gnc::bench::detail {

struct ThetaRows {
  std::vector<Leon2BenchRow> rows;
  std::string summary;  // catalog size, guest heap, samples
};

ThetaRows theta_rows(const std::string& scenario_path, const std::string& catalog_path, int samples);

}  // namespace gnc::bench::detail
