// Field-by-field equality of scenarios: every key of fields.hpp (doubles compared exactly).
#include <vector>

#include "fields.hpp"

namespace gnc::scenario {
namespace {

using namespace detail;

// First pass: the address of every field of one scenario, in visit order.
struct Addresses {
  std::vector<const void*> fields;
  template <class T, class K>
  void operator()(const Key&, const T& value, const K&) { fields.push_back(&value); }
  template <class S>
  void section(const Key&, S& value) { visit(*this, value); }
};

template <class T>
bool same_value(const T& a, const T& b) { return a == b; }
bool same_value(const OpenLoop& a, const OpenLoop& b) {
  if (a.constant_bank_deg != b.constant_bank_deg || a.schedule.size() != b.schedule.size()) return false;
  for (size_t i = 0; i < a.schedule.size(); ++i)
    if (a.schedule[i].time_s != b.schedule[i].time_s || a.schedule[i].bank_deg != b.schedule[i].bank_deg) return false;
  return true;
}

// Second pass over the other scenario: the same visit yields the same field types in the same order.
struct Equal {
  const std::vector<const void*>& other;
  size_t next = 0;
  bool same = true;
  template <class T, class K>
  void operator()(const Key&, const T& value, const K&) {
    same = same && same_value(value, *static_cast<const T*>(other[next]));
    ++next;
  }
  template <class S>
  void section(const Key&, S& value) { visit(*this, value); }
};

}  // namespace

bool operator==(const Scenario& a, const Scenario& b) {
  Scenario x = a, y = b;  // the visit takes the fields by reference; both passes only read them
  Addresses of_y;
  visit(of_y, y);
  Equal eq{of_y.fields};
  visit(eq, x);
  return eq.same;
}

}  // namespace gnc::scenario
