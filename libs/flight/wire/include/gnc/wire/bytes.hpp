// Big-endian packing with shifts (SPARC is big-endian; the wire format is defined that way on
// every side, so host and guest code are the same). Writer appends to a byte vector; Reader
// reads from a span and turns every overrun into ok() == false (no exceptions: portable).
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace gnc::wire {

class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) {
    out_.push_back(static_cast<std::uint8_t>(v >> 8));
    out_.push_back(static_cast<std::uint8_t>(v));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (24 - 8 * i)));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double d) {  // IEEE 754 binary64, most significant byte first
    std::uint64_t v;
    std::memcpy(&v, &d, 8);
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (56 - 8 * i)));
  }
  // u16 count, then the values.
  void f64s(const std::vector<double>& v) {
    u16(static_cast<std::uint16_t>(v.size()));
    for (double d : v) f64(d);
  }

 private:
  std::vector<std::uint8_t>& out_;
};

class Reader {
 public:
  Reader(const std::uint8_t* p, std::size_t n) : p_(p), n_(n) {}
  std::uint8_t u8() { return need(1) ? p_[pos_++] : 0; }
  std::uint16_t u16() {
    if (!need(2)) return 0;
    const std::uint16_t v = static_cast<std::uint16_t>(p_[pos_] << 8 | p_[pos_ + 1]);
    pos_ += 2;
    return v;
  }
  std::uint32_t u32() {
    if (!need(4)) return 0;
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = v << 8 | p_[pos_ + i];
    pos_ += 4;
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64() {
    if (!need(8)) return 0.0;
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = v << 8 | p_[pos_ + i];
    pos_ += 8;
    double d;
    std::memcpy(&d, &v, 8);
    return d;
  }
  void f64s(std::vector<double>& v) {
    const std::uint16_t n = u16();
    if (!need(8u * n)) return;
    v.resize(n);
    for (double& d : v) d = f64();
  }
  bool ok() const { return ok_; }
  // Everything read, nothing left over: the payload had exactly the expected size.
  bool done() const { return ok_ && pos_ == n_; }

 private:
  bool need(std::size_t k) {
    if (ok_ && n_ - pos_ >= k) return true;
    ok_ = false;
    return false;
  }
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace gnc::wire
