// Host-only catalog file helpers (target gnc_catalog_file): read and write a catalog file,
// throwing CatalogError with the file name and the decoder's message.
#pragma once

#include <filesystem>
#include <stdexcept>

#include "gnc/feedback_law/catalog.hpp"

namespace gnc::feedback_law {

class CatalogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Validates and writes atomically (temporary file, then rename).
void write_catalog_file(const std::filesystem::path& path, const Catalog& catalog);
// Reads a regular file within the catalog size limit (gnc::input_file) and decodes it (CRC,
// sizes and every number checked: decode, validate).
Catalog read_catalog_file(const std::filesystem::path& path);

}  // namespace gnc::feedback_law
