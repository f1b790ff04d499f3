// cases.csv and histories.csv while a campaign runs: every finished run is appended as soon as it
// finishes, in the order runs finish, its history (if kept) before its row, each with a single
// write(2) on a file opened O_APPEND. A campaign killed at any point leaves every finished row
// whole; a line the kill cut short has no newline, is not read (read_campaign_folder) and is
// dropped when the campaign resumes. At the end the campaign writes both files again, ordered
// by case and mode (write_campaign).
#pragma once

#include <string>
#include <vector>

#include "gnc/campaign/case_row.hpp"
#include "gnc/campaign/history.hpp"

namespace gnc::campaign {

class RowJournal {
 public:
  // Writes DIR/cases.csv (and DIR/histories.csv, removed when HISTORIES is empty) anew,
  // atomically, with the rows and histories given, then appends to them. Throws
  // std::runtime_error naming the file when it cannot.
  RowJournal(const std::string& dir, const std::vector<CaseRow>& rows, const std::vector<History>& histories);
  ~RowJournal();
  RowJournal(const RowJournal&) = delete;
  RowJournal& operator=(const RowJournal&) = delete;

  // Appends the run (history first, when not null); throws std::runtime_error when it cannot.
  void append(const CaseRow& row, const History* history);

 private:
  std::string dir_;
  int cases_fd_ = -1;
  int histories_fd_ = -1;
};

// Replaces PATH by TEXT atomically (PATH.tmp, then rename): a reader or a killed writer never
// leaves half a file. Throws std::runtime_error naming the file.
void replace_file(const std::string& path, const std::string& text);

}  // namespace gnc::campaign
