#include "byte_order.hpp"
#include "catalog_format.hpp"
#include "gnc/feedback_law/catalog.hpp"

namespace gnc::feedback_law {

namespace {

class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u32(std::uint32_t v) {
    std::uint8_t b[4];
    detail::put_u32(b, v);
    out_.insert(out_.end(), b, b + 4);
  }
  void i32(int v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v) {
    std::uint8_t b[8];
    detail::put_u64(b, detail::bits_of(v));
    out_.insert(out_.end(), b, b + 8);
  }
  void size(std::size_t n) { u32(static_cast<std::uint32_t>(n)); }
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
  std::vector<std::uint8_t> out(detail::kHeaderSize, 0);
  Writer w(out);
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
  const std::size_t payload = out.size() - detail::kHeaderSize;
  detail::put_u32(out.data(), kCatalogMagic);
  detail::put_u16(out.data() + 4, kCatalogVersion);
  detail::put_u16(out.data() + 6, multipliers ? detail::kFlagMultipliers : 0);
  detail::put_u64(out.data() + 8, payload);
  detail::put_u32(out.data() + 16, crc32(out.data() + detail::kHeaderSize, payload));
  return out;
}

}  // namespace gnc::feedback_law
