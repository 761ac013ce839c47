#pragma once
/// @file EnergyBudget.hpp
/// Mechanical energy of the fluid per unit length: kinetic, gravitational and compressive
/// (the internal energy the Tait equation of state stores), for stability and conservation
/// checks.

#include "fluid/ParticleSet.hpp"
#include "fluid/TaitEos.hpp"

namespace slamsph::fluid {

/// Energies of the fluid rows [J/m] and their mass [kg/m].
struct EnergyBudget {
  double kinetic = 0.0;    ///< Σ ½ m v²
  double potential = 0.0;  ///< Σ m g y (zero at y = 0)
  double compressive = 0.0;  ///< Σ m e(ρ), e(ρ) = ∫_{ρ0}^{ρ} P/ρ'² dρ' with the Tait EOS (3)
  double mass = 0.0;         ///< Σ m

  /// kinetic + potential + compressive.
  double total() const { return kinetic + potential + compressive; }
};

/// Specific compressive energy of the Tait EOS, Oger et al. 2006 eq. (3) with P0:
/// e(ρ) = κ[(ρ^{γ−1}/ρ0^γ − 1/ρ0)/(γ − 1) + 1/ρ − 1/ρ0] + P0(1/ρ0 − 1/ρ) [J/kg], so that
/// de/dρ = P/ρ²: with the continuity equation, d(m e)/dt = −(P/ρ) m ∇·v, the work of pressure.
double compressiveEnergy(const TaitEos& eos, double rho);

/// The energy budget of the fluid rows of `ps` under gravity `gravity` along −y (fixed order
/// of summation: bit-identical for any thread count).
EnergyBudget energyBudget(const ParticleSet& ps, const TaitEos& eos, double gravity);

}  // namespace slamsph::fluid
