#include "gnc/feedback_law/catalog_file.hpp"

#include <cstdio>
#include <fstream>

#include "gnc/input_file/input_file.hpp"

namespace gnc::feedback_law {

void write_catalog_file(const std::filesystem::path& path, const Catalog& catalog) {
  const std::string problem = validate(catalog);
  if (!problem.empty()) throw CatalogError(path.string() + ": refusing to write an inconsistent catalog: " + problem);
  const std::vector<std::uint8_t> bytes = encode(catalog);
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw CatalogError(tmp.string() + ": cannot open for writing");
    f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!f) throw CatalogError(tmp.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw CatalogError(path.string() + ": cannot rename " + tmp.string() + ": " + ec.message());
}

Catalog read_catalog_file(const std::filesystem::path& path) {
  std::string bytes;
  try {
    bytes = input_file::read(path.string(), input_file::Kind::Catalog);
  } catch (const input_file::Error& e) {
    throw CatalogError(e.what());
  }
  Catalog c;
  const DecodeResult r = decode(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), c);
  if (!r.ok()) throw CatalogError(path.string() + ": " + r.message);
  return c;
}

}  // namespace gnc::feedback_law
