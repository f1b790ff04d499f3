// "Did you mean" for unknown keys and choices.
#pragma once

#include <string>
#include <vector>

namespace gnc::scenario::detail {

// The candidate closest to word (case-insensitive Levenshtein distance) if close enough
// (distance <= 2, or <= a third of the longer of the two), else "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace gnc::scenario::detail
