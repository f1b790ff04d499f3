#include "gnc/launch/output_dir.hpp"

#include <fstream>

namespace gnc::launch {

namespace fs = std::filesystem;

void claim_output_dir(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st)) throw OutputRefused("exists and is not a folder");
  if (fs::is_directory(st)) {
    if (fs::exists(dir / kOutputMarker, ec)) return;  // written by gnc before
    if (!fs::is_empty(dir, ec) || ec)
      throw OutputRefused(std::string("holds files gnc did not write (no ") + kOutputMarker +
                          " marker): give a new or empty folder, gnc replaces nothing it did not write");
  } else {
    fs::create_directories(dir, ec);
    if (ec) throw OutputRefused("cannot create the output folder: " + ec.message());
  }
  std::ofstream f(dir / kOutputMarker);
  f << "This folder was written by gnc; a later run may replace the outputs it wrote here.\n";
  if (!f) throw OutputRefused(std::string("cannot write the marker file ") + kOutputMarker);
}

void check_output_file(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec))) return;
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::exists(folder / kOutputMarker, ec))
    throw OutputRefused(std::string("exists in a folder gnc did not write (no ") + kOutputMarker +
                        " marker): gnc replaces nothing it did not write");
}

}  // namespace gnc::launch
