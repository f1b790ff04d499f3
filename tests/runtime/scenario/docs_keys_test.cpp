// The key tables of docs/scenario.md give every scenario key with the unit, default and range
// of the code's one description (gnc::scenario::key_table), and no key the code does not have;
// its tables of the table columns and of the file size limits are those of the code too.
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gnc/input_file/input_file.hpp"
#include "gnc/models/csv_loaders.hpp"
#include "gnc/scenario/keys.hpp"
#include "scalar_text.hpp"

namespace gnc::scenario::test {
namespace {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

std::string row_text(const KeyRow& r) {
  return "| `" + r.key + "` | " + r.unit + " | " + r.default_value + " | " + r.range + " |";
}

// The rows of the tables under "## Keys": "| `key` | unit | default | range | meaning |", the key
// relative to the section heading ("### `guidance`..." -> "guidance.", "### Top level" -> "").
std::vector<KeyRow> documented_rows(const std::string& markdown) {
  std::vector<KeyRow> rows;
  std::istringstream in(markdown);
  std::string line, prefix;
  bool in_keys = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) in_keys = line == "## Keys";
    if (!in_keys) continue;
    if (line.rfind("### ", 0) == 0) {
      const size_t a = line.find('`'), b = line.find('`', a + 1);
      prefix = a == std::string::npos ? "" : line.substr(a + 1, b - a - 1) + ".";
      continue;
    }
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream cs(line.substr(1));
    for (std::string c; std::getline(cs, c, '|');) cells.push_back(trim(c));
    if (cells.size() < 4) {
      ADD_FAILURE() << "key row with fewer than 4 columns: " << line;
      continue;
    }
    rows.push_back({prefix + cells[0].substr(1, cells[0].size() - 2), cells[1], cells[2], cells[3]});
  }
  return rows;
}

TEST(DocsKeys, TablesMatchTheKeyDescription) {
  std::ifstream f(GNC_DOCS_SCENARIO_MD);
  std::stringstream md;
  md << f.rdbuf();
  const std::vector<KeyRow> docs = documented_rows(md.str());
  const std::vector<KeyRow> code = key_table();
  ASSERT_GT(code.size(), 100u);
  std::map<std::string, KeyRow> by_key;
  for (const KeyRow& r : docs) {
    EXPECT_TRUE(by_key.emplace(r.key, r).second) << "docs/scenario.md lists " << r.key << " twice";
  }
  for (const KeyRow& r : code) {
    const auto it = by_key.find(r.key);
    if (it == by_key.end()) {
      ADD_FAILURE() << "docs/scenario.md lacks " << r.key << "; expected a row starting\n" << row_text(r);
      continue;
    }
    EXPECT_EQ(row_text(it->second), row_text(r)) << "docs/scenario.md row of " << r.key << " (keys relative to the section heading)";
    by_key.erase(it);
  }
  for (const auto& [key, r] : by_key) ADD_FAILURE() << "docs/scenario.md lists " << key << ", which is no scenario key";
}

// The rows "| a | b | ... |" of the table that follows the heading line `heading`.
std::vector<std::vector<std::string>> table_after(const std::string& markdown, const std::string& heading) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(markdown);
  std::string line;
  bool found = false, in_table = false;
  while (std::getline(in, line)) {
    if (!found) {
      found = line == heading;
      continue;
    }
    if (line.rfind("|", 0) != 0) {
      if (in_table) break;
      continue;
    }
    in_table = true;
    if (line.rfind("|---", 0) == 0) continue;
    std::vector<std::string> cells;
    std::stringstream cs(line.substr(1));
    for (std::string c; std::getline(cs, c, '|');) cells.push_back(trim(c));
    rows.push_back(cells);
  }
  return rows;
}

std::string docs_text() {
  std::ifstream f(GNC_DOCS_SCENARIO_MD);
  std::stringstream md;
  md << f.rdbuf();
  return md.str();
}

TEST(DocsKeys, TableColumnRangesMatchTheLoaders) {
  const std::vector<std::vector<std::string>> rows = table_after(docs_text(), "### Table files");
  std::vector<std::string> documented, code;
  for (size_t i = 1; i < rows.size(); ++i) documented.push_back(rows[i][0] + " " + rows[i][1] + " " + rows[i][2] + " " + rows[i][3]);
  const std::pair<const char*, models::TableKind> kinds[] = {{"atmosphere", models::TableKind::Atmosphere},
                                                             {"aerodynamics", models::TableKind::Aerodynamics},
                                                             {"wind", models::TableKind::Wind}};
  for (const auto& [name, kind] : kinds)
    for (const models::TableColumn& c : models::table_columns(kind))
      code.push_back(std::string(name) + " `" + c.name + "` " + c.unit + " " + (c.min_excluded ? "(" : "[") +
                     detail::format_number(c.min) + ", " + detail::format_number(c.max) + "]");
  EXPECT_EQ(documented, code);
}

TEST(DocsKeys, FileLimitsMatchTheDoor) {
  const std::vector<std::vector<std::string>> rows = table_after(docs_text(), "## Input files: checked at the door");
  ASSERT_EQ(rows.size(), 5u);
  const input_file::Kind kinds[] = {input_file::Kind::Scenario, input_file::Kind::Table, input_file::Kind::Catalog,
                                    input_file::Kind::Recording};
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(rows[i + 1][1], input_file::limit_text(kinds[i])) << rows[i + 1][0];
}

TEST(DocsKeys, DocumentedRowsAreParsedAsExpected) {
  const std::vector<KeyRow> rows = documented_rows(
      "## Keys\n### Top level\n| `seed` | | 1 | any | m |\n### `guidance`: x\n| `a.b` | s | 2 | > 0 | |\n"
      "## Paths\n| `c` | | | | |\n");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].key, "seed");
  EXPECT_EQ(rows[1].key, "guidance.a.b");
  EXPECT_EQ(rows[1].unit, "s");
  EXPECT_EQ(rows[1].range, "> 0");
}

}  // namespace
}  // namespace gnc::scenario::test
