#include "gnc/replay/message_fields.hpp"

#include <type_traits>

#include "gnc/msg/fields.hpp"

namespace gnc::replay {

namespace {

// Every member as a number (integers, enums and booleans exactly representable), strings as
// text, vectors element by element with their length.
class Out {
 public:
  explicit Out(std::vector<Field>& f) : f_(f) {}
  template <class T>
  void operator()(const char* name, const T& v) {
    if constexpr (std::is_same_v<T, std::string>)
      f_.push_back({name, 0.0, v, true});
    else if constexpr (std::is_same_v<T, std::vector<double>>) {
      f_.push_back({std::string(name) + ".size", static_cast<double>(v.size()), {}, false});
      for (std::size_t i = 0; i < v.size(); ++i)
        f_.push_back({std::string(name) + "[" + std::to_string(i) + "]", v[i], {}, false});
    } else {
      f_.push_back({name, static_cast<double>(v), {}, false});
    }
  }

 private:
  std::vector<Field>& f_;
};

}  // namespace

std::vector<Field> fields_of(const msg::Message& m) {
  std::vector<Field> f;
  Out o(f);
  std::visit([&o](const auto& v) { msg::visit_fields(v, o); }, m);
  return f;
}

std::int64_t tick_group(const msg::Message& m) {
  struct Visitor {
    std::int64_t operator()(const msg::Tick& v) const { return v.tick_number; }
    std::int64_t operator()(const msg::TruthState& v) const { return v.tick; }
    std::int64_t operator()(const msg::ImuSample& v) const { return v.tick; }
    std::int64_t operator()(const msg::NavEstimate& v) const { return v.tick; }
    std::int64_t operator()(const msg::ReferenceTrajectory& v) const { return v.computed_tick; }
    std::int64_t operator()(const msg::BankCommand& v) const { return v.tick; }
    std::int64_t operator()(const msg::NodeStatus& v) const {
      const bool startup = v.state == msg::NodeState::Starting || v.state == msg::NodeState::Ready;
      return startup ? kStartGroup : v.tick;
    }
    std::int64_t operator()(const msg::RunResult&) const { return kEndGroup; }
  };
  return std::visit(Visitor{}, m);
}

}  // namespace gnc::replay
