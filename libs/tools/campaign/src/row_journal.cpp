#include "gnc/campaign/row_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace gnc::campaign {

namespace {

namespace fs = std::filesystem;

int open_append(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(p.string() + ": cannot open for appending: " + std::strerror(errno));
  return fd;
}

// One write(2) (repeated only if the kernel writes less), so that a finished line is whole.
void write_all(int fd, const std::string& text, const std::string& name) {
  size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(name + ": cannot write: " + std::strerror(errno));
    off += static_cast<size_t>(n);
  }
}

std::string without_header(const std::string& csv) { return csv.substr(csv.find('\n') + 1); }

}  // namespace

void replace_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.close();
    if (!f) throw std::runtime_error(tmp + ": cannot write");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot replace: " + ec.message());
}

RowJournal::RowJournal(const std::string& dir, const std::vector<CaseRow>& rows, const std::vector<History>& histories)
    : dir_(dir) {
  fs::create_directories(dir);
  std::string csv = csv_header();
  for (const CaseRow& r : rows) csv += csv_row(r);
  const fs::path cases = fs::path(dir) / "cases.csv", hist = fs::path(dir) / "histories.csv";
  replace_file(cases.string(), csv);
  if (histories.empty()) fs::remove(hist);
  else replace_file(hist.string(), histories_csv(histories));
  cases_fd_ = open_append(cases);
}

RowJournal::~RowJournal() {
  if (cases_fd_ >= 0) ::close(cases_fd_);
  if (histories_fd_ >= 0) ::close(histories_fd_);
}

void RowJournal::append(const CaseRow& row, const History* history) {
  if (history) {
    const fs::path hist = fs::path(dir_) / "histories.csv";
    if (histories_fd_ < 0) {
      if (!fs::exists(hist)) replace_file(hist.string(), histories_csv({}));
      histories_fd_ = open_append(hist);
    }
    write_all(histories_fd_, without_header(histories_csv({*history})), hist.string());
  }
  write_all(cases_fd_, csv_row(row), (fs::path(dir_) / "cases.csv").string());
}

}  // namespace gnc::campaign
