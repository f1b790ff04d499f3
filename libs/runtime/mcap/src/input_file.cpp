#include "input_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "gnc/mcap/error.hpp"

namespace gnc::mcap {

InputFile::InputFile(const std::string& path) : path_(path) {
  try {
    file_ = std::make_unique<input_file::File>(path, input_file::Kind::Recording);
  } catch (const input_file::Error& e) {
    throw Error(e.what());
  }
  fd_ = file_->fd();
  size_ = file_->size();
}

InputFile::InputFile(std::string name, std::vector<uint8_t> bytes)
    : memory_(std::move(bytes)), size_(memory_.size()), path_(std::move(name)) {}

std::vector<uint8_t> InputFile::read(uint64_t offset, uint64_t length, const char* what) const {
  if (offset > size_ || length > size_ - offset)
    throw Error(path_ + ": offset " + std::to_string(offset) + ": " + what + " of " +
                std::to_string(length) + " bytes runs past the end of the file (" +
                std::to_string(size_) + " bytes): file truncated or corrupt");
  if (fd_ < 0) {
    const auto from = memory_.begin() + static_cast<std::ptrdiff_t>(offset);
    return std::vector<uint8_t>(from, from + static_cast<std::ptrdiff_t>(length));
  }
  std::vector<uint8_t> buf(static_cast<size_t>(length));
  size_t done = 0;
  while (done < buf.size()) {
    const ssize_t n = ::pread(fd_, buf.data() + done, buf.size() - done,
                              static_cast<off_t>(offset + done));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(path_ + ": read failed at offset " + std::to_string(offset + done) + ": " +
                  std::strerror(errno));
    }
    if (n == 0) throw Error(path_ + ": file shrank while reading at offset " +
                            std::to_string(offset + done));
    done += static_cast<size_t>(n);
  }
  return buf;
}

}  // namespace gnc::mcap
