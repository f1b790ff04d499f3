// The exit codes of every gnc verb, mapped from errors in this one place (README): 0 success,
// 1 the run failed, 2 bad input (a file, option or key the user gave). A verb's callback is
//
//   rc = gnc::cli::run_verb("gnc prepare", [&] {
//     const Scenario s = gnc::cli::input([&] { return load_scenario(path); });  // throws: exit 2
//     ...                                                                        // throws: exit 1
//     return gnc::cli::kSuccess;                                                 // or its own code
//   });
#pragma once

#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>

namespace gnc::cli {

inline constexpr int kSuccess = 0;
inline constexpr int kRunFailed = 1;
inline constexpr int kBadInput = 2;

// An error in what the user gave.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs f, the part of a verb that reads and checks what the user gave: whatever it throws is
// bad input (rethrown as BadInput with the same message).
template <class F>
decltype(auto) input(F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const BadInput&) {
    throw;
  } catch (const std::exception& e) {
    throw BadInput(e.what());
  }
}

// Runs body and returns the exit code it returns. An exception from it is printed as
// "VERB: message" on err and gives kBadInput for BadInput and std::invalid_argument (what the
// libraries throw for a bad argument), else `failure` (kRunFailed unless the verb documents
// another code for a failed run).
inline int run_verb(const std::string& verb, const std::function<int()>& body, std::ostream& err = std::cerr,
                    int failure = kRunFailed) {
  try {
    return body();
  } catch (const BadInput& e) {
    err << verb << ": " << e.what() << '\n';
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    err << verb << ": " << e.what() << '\n';
    return kBadInput;
  } catch (const std::exception& e) {
    err << verb << ": " << e.what() << '\n';
    return failure;
  }
}

}  // namespace gnc::cli
