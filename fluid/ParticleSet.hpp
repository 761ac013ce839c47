#pragma once
/// @file ParticleSet.hpp
/// Structure-of-arrays particle storage: fluid particles first, ghost rows after them.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamsph::fluid {

/// Particle data as structure of arrays. Rows [0, fluidCount()) are fluid particles, rows
/// [fluidCount(), size()) are ghosts (and, with LevelBuffers, buffer rows after them) refreshed
/// from their sources every stage, so that one pair loop serves every interaction alike.
class ParticleSet {
 public:
  /// Number of fluid particles.
  std::size_t fluidCount() const { return n_fluid_; }
  /// Number of rows, fluid and ghosts.
  std::size_t size() const { return x.size(); }
  /// Number of rows after the fluid: ghosts, and buffer rows where there are any.
  std::size_t ghostCount() const { return size() - n_fluid_; }

  /// Appends one fluid particle (only while there are no ghosts).
  void addFluid(double px, double py, double pvx, double pvy, double prho, double ph, double pm,
                std::int64_t pid);
  /// Sets the number of ghost rows (their contents are filled by the ghost builder).
  void resizeGhosts(std::size_t n_ghosts);
  /// Reorders the fluid rows: new row k takes old row order[k]; ghost rows are dropped.
  void permuteFluid(const std::vector<std::size_t>& order);

  std::vector<double> x;         ///< position x [m]
  std::vector<double> y;         ///< position y [m]
  std::vector<double> vx;        ///< velocity x [m/s]
  std::vector<double> vy;        ///< velocity y [m/s]
  std::vector<double> rho;       ///< density [kg/m^3]
  std::vector<double> p;         ///< pressure [Pa]
  std::vector<double> c;         ///< local sound speed [m/s]
  std::vector<double> h;         ///< smoothing length, constant per particle [m]
  std::vector<double> m;         ///< mass per unit length [kg/m]
  std::vector<std::int64_t> id;  ///< permanent identifier (ghosts: -1 - source id)

 private:
  std::size_t n_fluid_ = 0;
};

}  // namespace slamsph::fluid
