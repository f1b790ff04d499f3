// The one exception type of gnc_mcap: a bad file or a failed write. The message names the file
// and, for a format error, the byte offset and what is wrong there.
#pragma once

#include <stdexcept>
#include <string>

namespace gnc::mcap {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gnc::mcap
