// Bounds-checked little-endian parsing of one record's content. Every read checks the remaining
// length first, so a corrupt length can never read past the buffer or allocate more than the
// buffer holds. A failure throws Error naming the file, the absolute offset and the field.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gnc/mcap/error.hpp"

namespace gnc::mcap {

class ByteCursor {
 public:
  // `base` is the file offset of data[0], used in error messages.
  ByteCursor(const std::string& file, uint64_t base, const uint8_t* data, size_t size)
      : file_(file), base_(base), p_(data), n_(size) {}

  uint8_t u8(const char* what) { return static_cast<uint8_t>(le(1, what)); }
  uint16_t u16(const char* what) { return static_cast<uint16_t>(le(2, what)); }
  uint32_t u32(const char* what) { return static_cast<uint32_t>(le(4, what)); }
  uint64_t u64(const char* what) { return le(8, what); }
  std::string str(const char* what) {
    const uint32_t len = u32(what);
    need(len, what);
    std::string s(reinterpret_cast<const char*>(p_ + pos_), len);
    pos_ += len;
    return s;
  }
  std::vector<uint8_t> bytes(uint64_t len, const char* what) {
    need(len, what);
    std::vector<uint8_t> b(p_ + pos_, p_ + pos_ + len);
    pos_ += static_cast<size_t>(len);
    return b;
  }
  // A sub-cursor over the next `len` bytes (for Map and Array fields).
  ByteCursor sub(uint64_t len, const char* what) {
    need(len, what);
    ByteCursor c(file_, base_ + pos_, p_ + pos_, static_cast<size_t>(len));
    pos_ += static_cast<size_t>(len);
    return c;
  }
  const uint8_t* here() const { return p_ + pos_; }
  size_t remaining() const { return n_ - pos_; }
  uint64_t offset() const { return base_ + pos_; }
  bool empty() const { return pos_ == n_; }
  void skip(uint64_t len, const char* what) {
    need(len, what);
    pos_ += static_cast<size_t>(len);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(file_ + ": offset " + std::to_string(base_ + pos_) + ": " + what);
  }

 private:
  void need(uint64_t len, const char* what) const {
    if (len > n_ - pos_)
      fail(std::string(what) + " needs " + std::to_string(len) + " bytes, record has " +
           std::to_string(n_ - pos_) + " left");
  }
  uint64_t le(int n, const char* what) {
    need(static_cast<uint64_t>(n), what);
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= uint64_t(p_[pos_ + i]) << (8 * i);
    pos_ += static_cast<size_t>(n);
    return v;
  }

  const std::string& file_;
  uint64_t base_;
  const uint8_t* p_;
  size_t n_;
  size_t pos_ = 0;
};

}  // namespace gnc::mcap
