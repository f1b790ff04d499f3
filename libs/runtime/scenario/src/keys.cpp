#include "gnc/scenario/keys.hpp"

#include "fields.hpp"

namespace gnc::scenario {
namespace {

using namespace detail;

class Rows {
 public:
  Rows(std::vector<KeyRow>& rows, std::string prefix) : rows_(rows), prefix_(std::move(prefix)) {}

  template <class T, class K>
  void operator()(const Key& k, const T& value, const K& kind) {
    rows_.push_back({prefix_ + k.name, k.unit, kind.doc_default(value), kind.doc()});
  }

  template <class S>
  void section(const Key& k, S& value) {
    Rows r(rows_, prefix_ + k.name + ".");
    visit(r, value);
  }

 private:
  std::vector<KeyRow>& rows_;
  std::string prefix_;
};

}  // namespace

std::vector<KeyRow> key_table() {
  std::vector<KeyRow> rows;
  Scenario defaults;
  Rows r(rows, "");
  visit(r, defaults);
  return rows;
}

}  // namespace gnc::scenario
