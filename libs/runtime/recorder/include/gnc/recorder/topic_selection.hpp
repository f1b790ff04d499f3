// Which project topics a recording takes: all eight by default, or those named (DDS topic
// names such as "gnc/tick") and/or those whose name matches an ECMAScript regular expression
// (std::regex_search). Names and the regex are alternatives: a topic is taken when either
// selects it.
#pragma once

#include <string>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::recorder {

// Topics in topic-id order. Throws std::invalid_argument for an unknown name (listing the
// known ones), a bad regex, or a selection that matches no topic.
std::vector<msg::Topic> select_topics(const std::vector<std::string>& names, const std::string& regex);

}  // namespace gnc::recorder
