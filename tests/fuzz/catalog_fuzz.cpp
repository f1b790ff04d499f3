// Sensitivity catalog decoder (feedback_law::decode): every input is decoded twice, as it is and
// with the header's payload size and CRC-32 made to match (so the fuzzer reaches the payload and
// the validation behind the checksum). For each: the streaming decoder fed in small pieces (as
// the LEON2 guest reads it) gives the same status and message as the whole-buffer decoder; a
// catalog that decodes is valid, encodes to bytes that decode to the same encoding, and the
// on-line search of Theta (the nearest reference, the interpolation between references, the
// nominal solution) runs on it without a memory or UB error.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "gnc/feedback_law/catalog.hpp"
#include "gnc/feedback_law/nearest_reference.hpp"
#include "gnc/feedback_law/reference_interpolation.hpp"
#include "gnc/wire/crc32.hpp"

namespace {

using namespace gnc;
using feedback_law::Catalog;

constexpr std::size_t kHeader = 20;  // magic u32, version u16, flags u16, size u64, CRC u32

struct Pieces {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  unsigned step = 0;
};

// 1 to 7 bytes a call, in a pattern that depends on the position.
std::size_t read_pieces(void* ctx, std::uint8_t* buffer, std::size_t n) {
  Pieces& p = *static_cast<Pieces*>(ctx);
  std::size_t k = 1 + (p.step++ * 5 + p.at) % 7;
  if (k > n) k = n;
  if (k > p.size - p.at) k = p.size - p.at;
  for (std::size_t i = 0; i < k; ++i) buffer[i] = p.data[p.at + i];
  p.at += k;
  return k;
}

void use(const Catalog& c) {
  fuzz::check(feedback_law::validate(c).empty(), "decode accepted a catalog validate refuses: " + feedback_law::validate(c));
  const std::vector<std::uint8_t> again = feedback_law::encode(c);
  Catalog back;
  const feedback_law::DecodeResult r = feedback_law::decode(again.data(), again.size(), back);
  fuzz::check(r.ok(), "the encoding of a decoded catalog does not decode: " + r.message);
  fuzz::check(feedback_law::encode(back) == again, "encode(decode(encode(c))) differs from encode(c)");

  const feedback_law::NearestSearch search(c);
  std::vector<std::vector<double>> ps(1, std::vector<double>(static_cast<std::size_t>(c.np), 0.0));
  for (Eigen::Index k = 0; k < c.dense_p.cols(); ++k)
    ps.emplace_back(c.dense_p.col(k).data(), c.dense_p.col(k).data() + c.np);
  sensitivity::SensitivityData mixed;
  Eigen::VectorXd z, scratch;
  for (const std::vector<double>& p : ps) {
    const feedback_law::NearestReference n = search.find(p.data());
    const auto& a = c.references.at(static_cast<std::size_t>(n.lower)).data;
    const auto& b = c.references.at(static_cast<std::size_t>(n.upper)).data;
    if (n.upper == n.lower || !feedback_law::same_active_set(a, b)) continue;  // as Theta (theta.cpp)
    feedback_law::interpolate_reference(a, b, n.s, mixed);
    if (c.with_nominal()) feedback_law::reference_solution(c, n.lower, n.s, n.tau, z, scratch);
  }
}

void decode_both_ways(const std::uint8_t* data, std::size_t size) {
  Catalog whole;
  const feedback_law::DecodeResult a = feedback_law::decode(data, size, whole);
  Catalog streamed;
  Pieces pieces{data, size};
  const feedback_law::DecodeResult b = feedback_law::decode_stream(&read_pieces, &pieces, streamed);
  fuzz::check(a.status == b.status && a.message == b.message,
              "decode and decode_stream disagree: '" + a.message + "' / '" + b.message + "'");
  if (a.ok()) use(whole);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  decode_both_ways(data, size);
  if (size < kHeader) return 0;
  std::vector<std::uint8_t> fixed(data, data + size);
  const std::uint64_t payload = size - kHeader;
  for (int i = 0; i < 8; ++i) fixed[8 + i] = static_cast<std::uint8_t>(payload >> (56 - 8 * i));
  const std::uint32_t crc = wire::crc32(fixed.data() + kHeader, payload);
  for (int i = 0; i < 4; ++i) fixed[16 + i] = static_cast<std::uint8_t>(crc >> (24 - 8 * i));
  decode_both_ways(fixed.data(), fixed.size());
  return 0;
}
