// Host-only CSV tables (target gnc_models_io; not portable: file I/O and exceptions).
// Atmosphere: columns altitude_m, density_kgm3, sound_speed_mps. Aerodynamics: mach, cd, cl.
// Wind: altitude_m, north_mps, east_mps. A header line naming the columns is required (any order,
// extra columns ignored; '#' lines and blank lines skipped); every row has the header's number
// of cells; the first column increases strictly; every value is a finite number within its
// column's range (table_columns, docs/scenario.md "Table files"). Errors throw std::runtime_error
// "NAME:LINE: column COLUMN: ...". The parse_* functions read text (fuzzing needs no files); the
// load_* functions read the file through gnc::input_file (regular files within the size limit).
#pragma once

#include <string>
#include <vector>

#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere.hpp"

namespace gnc::models {

// A column of a table file: header name, unit, and allowed values [min, max] (min excluded
// when min_excluded).
struct TableColumn {
  const char* name;
  const char* unit;
  double min;
  double max;
  bool min_excluded;
};

enum class TableKind { Atmosphere, Aerodynamics, Wind };
const std::vector<TableColumn>& table_columns(TableKind kind);  // the first column is the abscissa

// The columns of table_columns(kind), in that order, with the file line of each row.
struct TableRows {
  std::vector<std::vector<double>> columns;
  std::vector<long> lines;
};
TableRows parse_table_csv(const std::string& text, const std::string& name, TableKind kind);

AtmosphereTable parse_atmosphere_csv(const std::string& text, const std::string& name);
AeroTable parse_aero_csv(const std::string& text, const std::string& name);

AtmosphereTable load_atmosphere_csv(const std::string& path);
AeroTable load_aero_csv(const std::string& path);
TableRows load_wind_csv(const std::string& path);  // columns altitude_m, north_mps, east_mps

}  // namespace gnc::models
