// Each message's field list (gnc/msg/fields.hpp) agrees with its IDL (idl/<Message>.idl): the
// same members, in the same order, of corresponding types; and each enum has as many values.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "gnc/msg/fields.hpp"

namespace gnc::msg {
namespace {

using Members = std::vector<std::pair<std::string, std::string>>;  // (type, name) in order

std::string idl_text(const std::string& file) {
  std::ifstream in(std::string(GNC_IDL_DIR) + "/" + file);
  EXPECT_TRUE(in) << file;
  std::ostringstream s;
  s << in.rdbuf();
  return std::regex_replace(s.str(), std::regex("//[^\n]*"), "");  // comments out
}

std::string squeeze(const std::string& s) {
  return std::regex_replace(std::regex_replace(s, std::regex("\\s+"), " "), std::regex("^ | $"), "");
}

// The members of `struct name { ... };` in an IDL text.
Members idl_struct(const std::string& text, const std::string& name) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, std::regex("struct\\s+" + name + "\\s*\\{([^}]*)\\}")));
  Members out;
  std::istringstream body(m[1].str());
  for (std::string decl; std::getline(body, decl, ';');) {
    decl = squeeze(decl);
    if (decl.empty()) continue;
    const std::size_t at = decl.rfind(' ');
    out.emplace_back(decl.substr(0, at), decl.substr(at + 1));
  }
  return out;
}

// The number of enumerators of `enum name { ... };` in an IDL text.
unsigned idl_enum_count(const std::string& text, const std::string& name) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, std::regex("enum\\s+" + name + "\\s*\\{([^}]*)\\}"))) << name;
  const std::string body = squeeze(m[1].str());
  unsigned n = body.empty() ? 0 : 1;
  for (char c : body) n += c == ',';
  return n;
}

const char* idl_enum_name(ReferenceSource) { return "ReferenceSource"; }
const char* idl_enum_name(NodeId) { return "NodeId"; }
const char* idl_enum_name(NodeState) { return "NodeState"; }
const char* idl_enum_name(RunStatus) { return "RunStatus"; }

// The IDL type of a member of C++ type T (IDL 4 to C++ mapping).
template <class T>
std::string idl_type() {
  if constexpr (std::is_enum_v<T>) return idl_enum_name(T{});
  else if constexpr (std::is_same_v<T, std::uint32_t>) return "unsigned long";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "long";
  else if constexpr (std::is_same_v<T, double>) return "double";
  else if constexpr (std::is_same_v<T, bool>) return "boolean";
  else if constexpr (std::is_same_v<T, std::string>) return "string";
  else if constexpr (std::is_same_v<T, std::vector<double>>) return "sequence<double>";
  else return "(no IDL type)";
}

template <class M>
Members cpp_members() {
  Members out;
  const M m{};
  visit_fields(m, [&](const char* name, const auto& v) {
    out.emplace_back(idl_type<std::remove_cv_t<std::remove_reference_t<decltype(v)>>>(), name);
  });
  return out;
}

#define GNC_EXPECT_AGREES(T) EXPECT_EQ(cpp_members<T>(), idl_struct(idl_text(#T ".idl"), #T)) << #T;

TEST(IdlFields, EveryMessageHasTheMembersOfItsIdlInOrderAndOfItsTypes) { GNC_MSG_MESSAGES(GNC_EXPECT_AGREES) }

TEST(IdlFields, EveryEnumHasAsManyValuesAsItsIdl) {
  EXPECT_EQ(enum_count(ReferenceSource{}), idl_enum_count(idl_text("ReferenceTrajectory.idl"), "ReferenceSource"));
  EXPECT_EQ(enum_count(NodeId{}), idl_enum_count(idl_text("NodeStatus.idl"), "NodeId"));
  EXPECT_EQ(enum_count(NodeState{}), idl_enum_count(idl_text("NodeStatus.idl"), "NodeState"));
  EXPECT_EQ(enum_count(RunStatus{}), idl_enum_count(idl_text("RunResult.idl"), "RunStatus"));
}

// The check itself: a renamed, a missing or a retyped member is seen.
TEST(IdlFields, ADisagreementIsSeen) {
  const std::string idl = idl_text("ImuSample.idl");
  const Members cpp = cpp_members<ImuSample>();
  ASSERT_EQ(cpp, idl_struct(idl, "ImuSample"));
  const auto edited = [&](const std::string& from, const std::string& to) {
    return idl_struct(std::regex_replace(idl, std::regex(from), to), "ImuSample");
  };
  EXPECT_NE(cpp, edited("lift_mps2", "lift"));
  EXPECT_NE(cpp, edited("double lift_mps2;", ""));
  EXPECT_NE(cpp, edited("double drag_mps2", "float drag_mps2"));
  EXPECT_NE(cpp, edited("double drag_mps2;\\s*double lift_mps2;", "double lift_mps2; double drag_mps2;"));
}

}  // namespace
}  // namespace gnc::msg
