#include "fluid/LatticeLayout.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slamsph::fluid {

namespace {
double hydrostaticDensity(const TaitEos& eos, const LayoutParams& prm, double y) {
  const double depth = std::max(0.0, prm.surface_y - y);
  return eos.densityAtPressure(eos.params().p0 + eos.params().rho0 * prm.gravity * depth);
}
}  // namespace

void fillRectangle(ParticleSet& ps, const TaitEos& eos, const LayoutParams& prm, double x0,
                   double x1, double y0, double y1) {
  const double dx = prm.h / prm.h_over_dx;
  // Whole numbers of columns and rows; the spacing is adjusted (by less than half a spacing
  // over the block) so that the lattice fills the rectangle exactly, up to its walls.
  const long nx = std::max(1L, std::lround((x1 - x0) / dx));
  const long ny = std::max(1L, std::lround((y1 - y0) / dx));
  const double sx = (x1 - x0) / static_cast<double>(nx), sy = (y1 - y0) / static_cast<double>(ny);
  const double mass = eos.params().rho0 * sx * sy;
  for (long j = 0; j < ny; ++j) {
    const double y = y0 + (static_cast<double>(j) + 0.5) * sy;
    const double rho = hydrostaticDensity(eos, prm, y);
    for (long i = 0; i < nx; ++i) {
      const double x = x0 + (static_cast<double>(i) + 0.5) * sx;
      ps.addFluid(x, y, 0.0, 0.0, rho, prm.h, mass, static_cast<std::int64_t>(ps.fluidCount()));
    }
  }
}

void fillHalfDiscPolar(ParticleSet& ps, const TaitEos& eos, const LayoutParams& prm,
                       double radius) {
  const double dx = prm.h / prm.h_over_dx;
  const long n_rings = std::lround(std::floor(radius / dx + 1e-9));
  for (long k = 0; k < n_rings; ++k) {
    const double r = radius - (static_cast<double>(k) + 0.5) * dx;
    const long n = std::max(1L, std::lround(std::numbers::pi * r / dx));
    const double area = dx * std::numbers::pi * r / static_cast<double>(n);
    const double mass = eos.params().rho0 * area;
    for (long l = 0; l < n; ++l) {
      const double theta = std::numbers::pi + (static_cast<double>(l) + 0.5) * std::numbers::pi /
                                                  static_cast<double>(n);
      const double x = r * std::cos(theta), y = r * std::sin(theta);
      ps.addFluid(x, y, 0.0, 0.0, hydrostaticDensity(eos, prm, y), prm.h, mass,
                  static_cast<std::int64_t>(ps.fluidCount()));
    }
  }
}

void fillHalfDiscLattice(ParticleSet& ps, const TaitEos& eos, const LayoutParams& prm,
                         double radius) {
  const double dx = prm.h / prm.h_over_dx;
  const double mass = eos.params().rho0 * dx * dx;
  const double r_max = radius - 0.5 * dx;
  const long n = std::lround(std::floor(radius / dx + 1e-9));
  for (long j = 0; j < n; ++j) {
    const double y = -(static_cast<double>(j) + 0.5) * dx;
    for (long i = -n; i < n; ++i) {
      const double x = (static_cast<double>(i) + 0.5) * dx;
      if (x * x + y * y > r_max * r_max) continue;
      ps.addFluid(x, y, 0.0, 0.0, hydrostaticDensity(eos, prm, y), prm.h, mass,
                  static_cast<std::int64_t>(ps.fluidCount()));
    }
  }
}

}  // namespace slamsph::fluid
