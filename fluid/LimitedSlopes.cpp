#include "fluid/LimitedSlopes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fluid/CubicSplineKernel.hpp"

namespace slamsph::fluid {

namespace {

/// Sums of one field: Σ_j V_j (φ_j − φ_i) ∇_iW and the neighbours' extremes of φ.
struct FieldSums {
  double s[2] = {0.0, 0.0};
  double lo = 0.0, hi = 0.0;

  void add(double d_phi, double vgx, double vgy) {
    s[0] += d_phi * vgx;
    s[1] += d_phi * vgy;
    lo = std::min(lo, d_phi);
    hi = std::max(hi, d_phi);
  }
  /// A⁻¹·s (inv the inverse of A, row-major), limited so that |∇φ·δ| stays within [lo, hi].
  void slope(const double inv[4], double reach, double out[2]) const {
    out[0] = inv[0] * s[0] + inv[1] * s[1];
    out[1] = inv[2] * s[0] + inv[3] * s[1];
    const double reach_change = std::hypot(out[0], out[1]) * reach;
    if (reach_change <= 0.0) return;
    const double room = std::min(hi, -lo);  // the reconstruction reaches ±reach_change
    const double scale = std::min(1.0, room / reach_change);
    out[0] *= scale;
    out[1] *= scale;
  }
};

}  // namespace

FieldSlopes limitedSlopes(const ParticleSet& ps, const NeighbourList& nl, std::size_t i,
                          double reach) {
  const std::vector<std::uint32_t>& off = nl.offsets();
  const std::vector<std::uint32_t>& nbr = nl.neighbours();
  const double hi = ps.h[i];
  double a[4] = {0.0, 0.0, 0.0, 0.0};  // A_i, row-major
  FieldSums rho, vx, vy;
  for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
    const std::uint32_t j = nbr[k];
    const double dx = ps.x[i] - ps.x[j], dy = ps.y[i] - ps.y[j];
    const double f = CubicSplineKernel::gradFactor(std::sqrt(dx * dx + dy * dy), hi);
    if (f == 0.0) continue;
    const double v = ps.m[j] / ps.rho[j];
    const double gx = v * f * dx, gy = v * f * dy;  // V_j ∇_iW
    a[0] -= gx * dx;
    a[1] -= gx * dy;
    a[2] -= gy * dx;
    a[3] -= gy * dy;
    rho.add(ps.rho[j] - ps.rho[i], gx, gy);
    vx.add(ps.vx[j] - ps.vx[i], gx, gy);
    vy.add(ps.vy[j] - ps.vy[i], gx, gy);
  }
  FieldSlopes out;
  const double det = a[0] * a[3] - a[1] * a[2];
  if (!(det >= 0.25)) return out;
  const double inv[4] = {a[3] / det, -a[1] / det, -a[2] / det, a[0] / det};
  rho.slope(inv, reach, out.rho);
  vx.slope(inv, reach, out.vx);
  vy.slope(inv, reach, out.vy);
  return out;
}

}  // namespace slamsph::fluid
