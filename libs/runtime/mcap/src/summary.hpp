// The footer and the summary section: what an indexed reader starts from, and what recovery
// checks schemas and channels against (when the summary CRC verifies).
#pragma once

#include <cstdint>
#include <vector>

#include "data_scanner.hpp"
#include "gnc/mcap/records.hpp"
#include "input_file.hpp"

namespace gnc::mcap {

struct SummarySection {
  uint64_t data_end_offset = 0;  // offset of the data end record before the summary
  Catalog catalog;               // the summary's schemas and channels
  std::vector<ChunkIndex> chunks;
  Statistics stats;
  bool have_stats = false;
};

// The footer before the closing magic; an unfinished file's error names `gnc bag recover`.
Footer read_footer(const InputFile& f, uint64_t header_end);

// Reads the summary that `footer` points to (footer.summary_start != 0): the data end record
// before it, the summary CRC when stored, the records allowed there, chunk indexes that point
// inside the data section, channels whose schema is known. Throws Error on any defect.
SummarySection read_summary(const InputFile& f, uint64_t header_end, const Footer& footer);

}  // namespace gnc::mcap
