#pragma once
/// @file LatticeLayout.hpp
/// Initial particle layouts with a hydrostatic density.

#include "fluid/ParticleSet.hpp"
#include "fluid/TaitEos.hpp"

namespace slamsph::fluid {

/// Common layout parameters.
struct LayoutParams {
  double h = 0.01;          ///< smoothing length [m]
  double h_over_dx = 1.23;  ///< h/Δx, Oger et al. 2006 (37)
  double gravity = 9.81;    ///< |g| for the hydrostatic density (0: uniform ρ0) [m/s^2]
  double surface_y = 0.0;   ///< free-surface height of the hydrostatic pressure [m]
};

/// Fills the rectangle [x0, x1] × [y0, y1] with a Cartesian lattice of spacing close to
/// Δx = h/(h/Δx), adjusted so whole rows and columns fill it with the first and last Δx/2
/// inside its edges; masses ρ0·Δx_x·Δx_y, densities hydrostatic below
/// `surface_y` (P = ρ0·g·depth inverted through the Tait EOS).
void fillRectangle(ParticleSet& ps, const TaitEos& eos, const LayoutParams& prm, double x0,
                   double x1, double y0, double y1);

/// Fills the lower half disc of centre (0, 0) and radius R with rings of spacing Δx
/// (ring k at R − (k + ½)Δx, as many particles as its half circumference holds), masses from
/// ρ0 and the area each particle stands for; hydrostatic density below y = 0.
void fillHalfDiscPolar(ParticleSet& ps, const TaitEos& eos, const LayoutParams& prm, double radius);

/// Fills the lower half disc of centre (0, 0) and radius R with a Cartesian lattice of spacing
/// Δx = h/(h/Δx): x = (i + ½)Δx, symmetric about x = 0, and y = −(j + ½)Δx, each node kept
/// when it is at least Δx/2 inside the wall; masses ρ0·Δx², hydrostatic density below y = 0.
/// The lattice that adaptive refinement splits into nested lattices of Δx/2, Δx/4, ... (a
/// split's children fill their parent's cell), as the rings of the other layouts do not.
void fillHalfDiscLattice(ParticleSet& ps, const TaitEos& eos, const LayoutParams& prm,
                         double radius);

}  // namespace slamsph::fluid
