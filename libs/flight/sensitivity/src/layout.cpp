#include "gnc/sensitivity/layout.hpp"

#include <climits>

namespace gnc::sensitivity {

std::string Layout::validate() const {
  if (nx < 1) return "layout: nx must be >= 1";
  if (nu < 1) return "layout: nu must be >= 1";
  if (nc < 0 || n_initial < 0 || n_final < 0) return "layout: negative constraint count";
  if (lu() < 2) return "layout: tau needs at least 2 points (4.74)";
  if (tau.front() != 0.0 || tau.back() != 1.0) return "layout: tau must start at 0 and end at 1";
  for (int i = 1; i < lu(); ++i)
    if (!(tau[i] > tau[i - 1])) return "layout: tau must be strictly increasing";
  if (lx() < 2) return "layout: nodes needs at least 2 entries (T_x contains 0 and 1, 4.81)";
  if (nodes.front() != 0 || nodes.back() != lu() - 1)
    return "layout: nodes must start at 0 and end at lu-1";
  for (int k = 1; k < lx(); ++k)
    if (nodes[k] <= nodes[k - 1]) return "layout: nodes must be strictly increasing";
  // nz() and ng() count in int: counts whose variables or constraints do not fit are refused
  // (a decoded catalog's counts come from its file).
  const long long points = lu(), state_nodes = lx();
  const long long variables = static_cast<long long>(nu) * points + static_cast<long long>(nx) * state_nodes + 1;
  const long long constraints = static_cast<long long>(nx) * (state_nodes - 1) + n_initial + n_final +
                                static_cast<long long>(nc) * points;
  if (variables > INT_MAX || constraints > INT_MAX) return "layout: more variables or constraints than an int counts";
  return {};
}

std::vector<double> equidistant_grid(int lu) {
  std::vector<double> tau(lu < 2 ? 0 : lu);
  for (int i = 0; i < static_cast<int>(tau.size()); ++i)
    tau[i] = static_cast<double>(i) / static_cast<double>(lu - 1);
  if (!tau.empty()) tau.back() = 1.0;
  return tau;
}

std::vector<int> shooting_nodes(int lu, int arcs) {
  std::vector<int> nodes;
  if (lu < 2 || arcs < 1 || arcs > lu - 1) return nodes;
  const int steps = lu - 1;
  for (int k = 0; k <= arcs; ++k) nodes.push_back(static_cast<int>((static_cast<long>(k) * steps) / arcs));
  return nodes;
}

}  // namespace gnc::sensitivity
