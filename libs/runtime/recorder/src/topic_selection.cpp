#include "gnc/recorder/topic_selection.hpp"

#include <regex>
#include <set>
#include <stdexcept>

namespace gnc::recorder {

namespace {
std::string known_names() {
  std::string s;
  for (int i = 0; i < msg::kTopicCount; ++i) s += std::string(i ? ", " : "") + msg::topic_name(static_cast<msg::Topic>(i));
  return s;
}
}  // namespace

std::vector<msg::Topic> select_topics(const std::vector<std::string>& names, const std::string& regex) {
  std::set<int> chosen;
  for (const std::string& n : names) {
    int found = -1;
    for (int i = 0; i < msg::kTopicCount; ++i)
      if (n == msg::topic_name(static_cast<msg::Topic>(i))) found = i;
    if (found < 0) throw std::invalid_argument("--topics: unknown topic '" + n + "' (known: " + known_names() + ")");
    chosen.insert(found);
  }
  if (!regex.empty()) {
    std::regex re;
    try {
      re = std::regex(regex, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      throw std::invalid_argument("--regex: '" + regex + "' is not a valid regular expression: " + e.what());
    }
    for (int i = 0; i < msg::kTopicCount; ++i)
      if (std::regex_search(msg::topic_name(static_cast<msg::Topic>(i)), re)) chosen.insert(i);
  }
  if (names.empty() && regex.empty())
    for (int i = 0; i < msg::kTopicCount; ++i) chosen.insert(i);
  if (chosen.empty()) throw std::invalid_argument("--regex: '" + regex + "' matches no topic (known: " + known_names() + ")");
  std::vector<msg::Topic> out;
  for (int i : chosen) out.push_back(static_cast<msg::Topic>(i));
  return out;
}

}  // namespace gnc::recorder
