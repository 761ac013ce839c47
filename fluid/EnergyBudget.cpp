#include "fluid/EnergyBudget.hpp"

#include <cmath>

namespace slamsph::fluid {

double compressiveEnergy(const TaitEos& eos, double rho) {
  const TaitParams& p = eos.params();
  const double g = p.gamma;
  const double k = eos.kappa();
  return k * ((std::pow(rho, g - 1.0) / std::pow(p.rho0, g) - 1.0 / p.rho0) / (g - 1.0) +
              1.0 / rho - 1.0 / p.rho0) +
         p.p0 * (1.0 / p.rho0 - 1.0 / rho);
}

EnergyBudget energyBudget(const ParticleSet& ps, const TaitEos& eos, double gravity) {
  EnergyBudget e;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const double m = ps.m[i];
    e.kinetic += 0.5 * m * (ps.vx[i] * ps.vx[i] + ps.vy[i] * ps.vy[i]);
    e.potential += m * gravity * ps.y[i];
    e.compressive += m * compressiveEnergy(eos, ps.rho[i]);
    e.mass += m;
  }
  return e;
}

}  // namespace slamsph::fluid
