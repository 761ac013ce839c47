#pragma once
/// @file LimitedSlopes.hpp
/// Limited gradients of density and velocity at a particle, for a linear reconstruction of its
/// fields about it (the children of a split).

#include <cstddef>

#include "fluid/NeighbourList.hpp"
#include "fluid/ParticleSet.hpp"

namespace slamsph::fluid {

/// The gradients (∂/∂x, ∂/∂y) of ρ, v_x and v_y at one particle.
struct FieldSlopes {
  double rho[2] = {0.0, 0.0};  ///< ∇ρ [kg/m^4]
  double vx[2] = {0.0, 0.0};   ///< ∇v_x [1/s]
  double vy[2] = {0.0, 0.0};   ///< ∇v_y [1/s]
};

/// Gradients of ρ, v_x and v_y at fluid row i over its Verlet neighbours (fluid and ghosts):
/// the renormalised SPH gradient ∇φ_i = A_i⁻¹ Σ_j V_j (φ_j − φ_i) ∇_iW(x_ij, h_i), with
/// A_i = Σ_j V_j ∇_iW(x_ij, h_i) ⊗ (x_j − x_i) (Bonet & Lok 1999), exact for a linear field
/// whatever the spacing. Each gradient is then limited (Barth & Jespersen 1989) so that
/// φ_i + ∇φ_i·δ stays within the neighbours' extremes of φ for every |δ| ≤ reach: a
/// reconstruction adds no new extremum at a shock or a jet root. Where A_i is near singular
/// (det A_i < 0.25: a free surface or a thin jet, whose kernel is far from complete) the slopes
/// are zero.
FieldSlopes limitedSlopes(const ParticleSet& ps, const NeighbourList& nl, std::size_t i,
                          double reach);

}  // namespace slamsph::fluid
