#include "catalog_format.hpp"
#include "gnc/feedback_law/catalog.hpp"
#include "gnc/wire/bytes.hpp"
#include "gnc/wire/crc32.hpp"

namespace gnc::feedback_law {

namespace {

// Composite fields on top of the big-endian primitives of gnc::wire::Writer.
class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : w_(out), out_(out) {}
  void u8(std::uint8_t v) { w_.u8(v); }
  void i32(int v) { w_.i32(v); }
  void f64(double v) { w_.f64(v); }
  void size(std::size_t n) { w_.u32(static_cast<std::uint32_t>(n)); }
  void str(const std::string& s) {
    size(s.size());
    out_.insert(out_.end(), s.begin(), s.end());
  }
  void doubles(const std::vector<double>& v) {
    size(v.size());
    for (double d : v) f64(d);
  }
  void vec(const Eigen::VectorXd& v) {
    size(static_cast<std::size_t>(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) f64(v[i]);
  }
  void mat(const Eigen::MatrixXd& m) {  // rows, cols, column-major values
    size(static_cast<std::size_t>(m.rows()));
    size(static_cast<std::size_t>(m.cols()));
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) f64(m(i, j));
  }

 private:
  wire::Writer w_;
  std::vector<std::uint8_t>& out_;
};

void write_layout(Writer& w, const sensitivity::Layout& L) {
  w.i32(L.nx);
  w.i32(L.nu);
  w.i32(L.nc);
  w.i32(L.n_initial);
  w.i32(L.n_final);
  w.u8(L.free_duration ? 1 : 0);
  w.doubles(L.tau);
  w.size(L.nodes.size());
  for (int n : L.nodes) w.i32(n);
}

void write_data(Writer& w, const sensitivity::SensitivityData& d, bool multipliers) {
  w.vec(d.z0);
  w.vec(d.p0);
  w.vec(d.z_offset);
  w.mat(d.dzdp);
  w.mat(d.dzdq);
  if (multipliers) {
    w.vec(d.mu0);
    w.mat(d.dmudp);
    w.mat(d.dmudq);
  }
  w.size(d.active_constraints.size());
  for (int m : d.active_constraints) w.i32(m);
  w.size(d.active_bounds.size());
  for (const sensitivity::ActiveBound& b : d.active_bounds) {
    w.i32(b.variable);
    w.u8(b.upper ? 1 : 0);
    w.f64(b.bound);
  }
  w.size(d.activations.size());  // version 2
  for (const sensitivity::BoundActivation& a : d.activations) {
    w.i32(a.bound.variable);
    w.u8(a.bound.upper ? 1 : 0);
    w.f64(a.bound.bound);
    w.vec(a.direction);
  }
  w.i32(d.n_eq);
  w.vec(d.z_lower);
  w.vec(d.z_upper);
  w.i32(d.n_controls);
  w.i32(d.nx);
  w.i32(d.defects_per_state);
}

}  // namespace

std::vector<std::uint8_t> encode(const Catalog& c) {
  const bool multipliers = c.with_multipliers();
  std::vector<std::uint8_t> payload;
  Writer w(payload);
  w.str(c.problem);
  w.str(c.metadata);
  write_layout(w, c.layout);
  w.i32(c.np);
  w.f64(c.nominal_duration);
  w.doubles(c.weights);
  w.doubles(c.dense_tau);
  w.mat(c.dense_p);
  w.size(c.references.size());
  for (const Reference& r : c.references) {
    w.f64(r.tau);
    w.f64(r.time);
    write_data(w, r.data, multipliers);
  }
  w.doubles(c.nominal_tau);
  w.mat(c.nominal_u);
  w.mat(c.nominal_x);

  std::vector<std::uint8_t> out;
  out.reserve(detail::kHeaderSize + payload.size());
  wire::Writer h(out);
  h.u32(kCatalogMagic);
  h.u16(kCatalogVersion);
  h.u16(multipliers ? detail::kFlagMultipliers : 0);
  const std::uint64_t n = payload.size();
  h.u32(static_cast<std::uint32_t>(n >> 32));
  h.u32(static_cast<std::uint32_t>(n));
  h.u32(wire::crc32(payload.data(), payload.size()));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

}  // namespace gnc::feedback_law
