#include "fluid/HealthCheck.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace slamsph::fluid {

std::string HealthReport::describe() const {
  std::ostringstream out;
  out.precision(6);
  switch (cause) {
    case Cause::None:
      return "";
    case Cause::NonFinite:
      out << "non-finite state of particle id " << id;
      break;
    case Cause::DensityOutOfRange:
      out << "density " << rho << " kg/m^3 of particle id " << id << " is outside the band ["
          << rho_min << ", " << rho_max << "] kg/m^3 (run.density_min_ratio, _max_ratio)";
      break;
    case Cause::InsideHull:
      out << "fluid particle id " << id << " is " << depth << " m (" << depth / h
          << " h) inside hull " << hull;
      break;
  }
  out << " at (" << x << ", " << y << ") m";
  return out.str();
}

HealthReport checkHealth(const FluidSolver& fluid, const HealthLimits& limits) {
  const ParticleSet& ps = fluid.particles();
  const WallSet& walls = fluid.walls();
  const std::size_t n = ps.fluidCount();
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  std::size_t bad_finite = none, bad_rho = none, bad_hull = none;
  const int hulls = limits.hull_depth_over_h > 0.0 ? static_cast<int>(walls.hullCount()) : 0;
#pragma omp parallel for schedule(static) reduction(min : bad_finite, bad_rho, bad_hull)
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(ps.x[i] + ps.y[i] + ps.vx[i] + ps.vy[i] + ps.rho[i])) {
      bad_finite = std::min(bad_finite, i);
      continue;
    }
    if (!(ps.rho[i] >= limits.rho_min && ps.rho[i] <= limits.rho_max)) {
      bad_rho = std::min(bad_rho, i);
    }
    for (int k = 0; k < hulls; ++k) {
      if (walls.hullDepth(k, ps.x[i], ps.y[i]) > limits.hull_depth_over_h * ps.h[i]) {
        bad_hull = std::min(bad_hull, i);
      }
    }
  }
  HealthReport r;
  r.rho_min = limits.rho_min;
  r.rho_max = limits.rho_max;
  std::size_t row = none;
  if (bad_finite != none) {
    r.cause = HealthReport::Cause::NonFinite;
    row = bad_finite;
  } else if (bad_rho != none) {
    r.cause = HealthReport::Cause::DensityOutOfRange;
    row = bad_rho;
  } else if (bad_hull != none) {
    r.cause = HealthReport::Cause::InsideHull;
    row = bad_hull;
    for (int k = 0; k < hulls && r.hull < 0; ++k) {
      const double depth = walls.hullDepth(k, ps.x[row], ps.y[row]);
      if (depth > limits.hull_depth_over_h * ps.h[row]) {
        r.hull = k;
        r.depth = depth;
      }
    }
  }
  if (row != none) {
    r.id = ps.id[row];
    r.x = ps.x[row];
    r.y = ps.y[row];
    r.rho = ps.rho[row];
    r.h = ps.h[row];
  }
  return r;
}

double bulkSpeed(const ParticleSet& ps, double fraction, std::vector<double>& speed2) {
  const std::size_t n = ps.fluidCount();
  if (n == 0) return 0.0;
  speed2.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    speed2[i] = ps.vx[i] * ps.vx[i] + ps.vy[i] * ps.vy[i];
  const auto k =
      static_cast<std::size_t>(std::clamp(fraction, 0.0, 1.0) * static_cast<double>(n - 1));
  std::nth_element(speed2.begin(), speed2.begin() + static_cast<std::ptrdiff_t>(k), speed2.end());
  return std::sqrt(speed2[k]);
}

}  // namespace slamsph::fluid
