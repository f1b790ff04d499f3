// The folders and files gnc writes its results to (output.dir, gnc launch --out, gnc mc --out,
// --record): a folder must be new, empty, or one gnc wrote before, which holds the marker file
// .gnc-output; anything else is refused, so that gnc never replaces or deletes a file it did
// not write (docs/scenario.md, "Output folder").
#pragma once

#include <filesystem>
#include <stdexcept>

namespace gnc::launch {

inline constexpr const char* kOutputMarker = ".gnc-output";

// Refused output folder or file; what() is the reason without the path.
class OutputRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Creates the folder (and its parents) if it is new, and writes the marker into a new or empty
// folder; accepts a folder with the marker. Throws OutputRefused otherwise.
void claim_output_dir(const std::filesystem::path& dir);

// A file to be written: it must not exist yet unless its folder holds the marker.
void check_output_file(const std::filesystem::path& file);

}  // namespace gnc::launch
