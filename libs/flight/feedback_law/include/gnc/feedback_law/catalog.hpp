// The sensitivity catalog of the feedback law Theta (thesis Section 5.6, Algorithm 2 output):
// the references along the nominal trajectory, each the solution and parametric sensitivities
// of the closed-loop sub-problem OCP(5.49)(p0(i)) started at tau(i) in T_nom, plus what the
// nearest-reference search needs (weights of (5.61), p0(tau) on T_dense (5.79)).
// Portable: std + Eigen, no exceptions, no files. Format: docs/feedback_law.md.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gnc/sensitivity/layout.hpp"
#include "gnc/sensitivity/sensitivity_data.hpp"

namespace gnc::feedback_law {

constexpr std::uint32_t kCatalogMagic = 0x474E4353u;  // "GNCS" on disk
constexpr std::uint16_t kCatalogVersion = 2;  // 2: bound activations per reference

// One reference: sub-problem i, started on the nominal at tau(i).
struct Reference {
  double tau = 0.0;   // tau(i) in T_nom: normalised nominal open-loop time (5.63)
  double time = 0.0;  // t(i) = tau(i) * nominal_duration: nominal time since the start [s] (5.70)
  // Solution and sensitivities of the sub-problem on its own normalised time tau_i in [0, 1]
  // (5.67), every reference with the same Catalog::layout (Remark 5.78). data.p0 = p0(i) (5.64).
  // The multiplier parts (mu0, dmudp, dmudq) may be empty in every reference (catalog flag):
  // then the deactivation criterion of Remark 5.31 is not available online.
  sensitivity::SensitivityData data;
};

struct Catalog {
  std::uint16_t version = kCatalogVersion;  // set by decode; encode always writes kCatalogVersion
  std::string problem;                      // problem identifier, e.g. "mars_entry/time/ms20x4"
  std::string metadata;                     // free-form readable text (YAML or JSON): grid, weights, solver statistics
  sensitivity::Layout layout;               // transcription of every sub-problem (Appendix E)
  int np = 0;                               // parameters
  double nominal_duration = 0.0;            // t_d* of the nominal open-loop solution [s]
  std::vector<double> weights;              // np: diagonal of W of the nearest-reference norm (5.59-5.61)
  std::vector<double> dense_tau;            // T_dense in [0, 1[, strictly ascending, contains every tau(i) (5.79)
  Eigen::MatrixXd dense_p;                  // np x |T_dense|: p0(tau) on T_dense (5.52)
  std::vector<Reference> references;        // ascending tau(i): T_nom, tau(1) = 0 (5.63)
  // Optional: the nominal open-loop solution (Algorithm 2, line 3) on its own normalised grid,
  // from which Theta takes the solution at tau(r) between references by the Principle of
  // Optimality (5.67-5.69) (docs/feedback_law.md). All empty, or all of one length.
  std::vector<double> nominal_tau;          // strictly ascending from 0 to 1
  Eigen::MatrixXd nominal_u;                // nu x |nominal_tau|
  Eigen::MatrixXd nominal_x;                // nx x |nominal_tau|

  int nz() const { return layout.nz(); }
  int lp() const { return static_cast<int>(references.size()); }
  bool with_nominal() const { return !nominal_tau.empty(); }
  bool with_multipliers() const { return !references.empty() && references.front().data.mu0.size() > 0; }
};

// Empty if the catalog is consistent (check_structure, then check_numbers), else a message naming
// the offending field (and reference index, row and column).
std::string validate(const Catalog& catalog);
// Sizes, orderings (tau increasing), T_nom in T_dense.
std::string check_structure(const Catalog& catalog);
// Every number finite; variable bounds may be infinite (unbounded) but not NaN, lower <= upper.
// Needs a consistent structure.
std::string check_numbers(const Catalog& catalog);

// Big-endian bytes: header (magic, version, flags, payload size, CRC-32 of the payload,
// gnc::wire::crc32) and payload. The catalog should be valid (validate); decode refuses an inconsistent one.
std::vector<std::uint8_t> encode(const Catalog& catalog);

enum class DecodeStatus {
  Ok,
  Truncated,          // fewer bytes than the header or the payload size announce
  BadMagic,           // not a catalog
  BadVersion,         // a format version this build does not read
  BadChecksum,        // CRC-32 of the payload differs: corrupted
  InconsistentSizes,  // a size, index or order in the payload contradicts another (check_structure)
  TrailingBytes,      // more bytes than the header announces
  BadNumber           // a number that is not finite, though the CRC is right (check_numbers)
};

const char* to_string(DecodeStatus status);

struct DecodeResult {
  DecodeStatus status = DecodeStatus::Ok;
  std::string message;  // empty when ok, else names the field and byte offset
  bool ok() const { return status == DecodeStatus::Ok; }
};

// Decodes a whole catalog held in memory. On failure `out` is left empty (Catalog{}).
DecodeResult decode(const std::uint8_t* data, std::size_t size, Catalog& out);

// Streaming decoder for small-memory targets (the LEON2 guest has 64 MB): `read` copies up to n
// bytes into buffer and returns how many it copied (0 at the end). The catalog is filled while
// reading; the checksum is verified at the end (on failure `out` is left empty).
using ReadFn = std::size_t (*)(void* context, std::uint8_t* buffer, std::size_t n);
DecodeResult decode_stream(ReadFn read, void* context, Catalog& out);

}  // namespace gnc::feedback_law
