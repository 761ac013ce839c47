#pragma once
/// @file GhostBuilder.hpp
/// Ghost particles of free-slip walls, Oger et al. 2006 §2.2.6 (28)-(31).

#include <cstdint>
#include <vector>

#include "fluid/ParticleSet.hpp"
#include "fluid/TaitEos.hpp"
#include "fluid/WallSet.hpp"

namespace slamsph::fluid {

/// Which fluid row a ghost mirrors and through which wall primitive(s).
struct GhostRef {
  std::uint32_t source;  ///< fluid row mirrored
  std::int32_t first;    ///< first mirror (wall primitive index)
  std::int32_t second;   ///< second mirror at a concave corner, or −1
};

/// How a ghost's pressure is obtained from its source.
enum class GhostPressure {
  Copy,        ///< P_g = P_s, Oger et al. 2006 (30)
  Hydrostatic  ///< P_g = P_s + ρ_s·g·(y_s − y_g), the hydrostatic wall correction of
               ///< Adami, Hu & Adams 2012 (their eq. 27 without wall acceleration)
};

/// Ghost-state options.
struct GhostOptions {
  GhostPressure pressure = GhostPressure::Copy;  ///< pressure rule
  double gravity = 0.0;                          ///< |g| along −y [m/s^2]
  const TaitEos* eos = nullptr;                  ///< for ρ_g, c_g from P_g (Hydrostatic)
  /// Width of the strip over which the images of two faces of a hull cross-fade at their
  /// bisector (WallSet::imageWeight), in units of the source's h: about half a spacing, so
  /// that a particle crossing it at the speed of the flow fades over several steps.
  double fade_band_h = 0.5;
};

/// Creates the ghost rows of a ParticleSet and refreshes them from their sources.
///
/// At each neighbour-list build, every fluid particle within `reach` = 2h_i + s_i (s_i its skin)
/// of a fixed wall it faces gets one ghost per such wall, plus the doubly mirrored image at a
/// concave corner it is near to both walls of. On a hull the selection is a superset: every face
/// within reach, facing or not, and every concave corner of two such faces. The ghost rows and
/// their sources are then fixed until the next build (the neighbour list holds them); each
/// Runge-Kutta stage refreshes positions, velocities and the copied P, ρ, c, h, m. At the start
/// of each step (and at a build) a hull image gets its mass in the share it belongs (the source
/// faces the face, and WallSet::imageWeight: the face is the nearest part of the hull,
/// cross-faded at the bisector of two faces), held through the step's stages. An image that does
/// not belong has mass 0, so it adds nothing to any sum: the set of images that count follows
/// the particles and the body between builds, whenever the list was built.
class GhostBuilder {
 public:
  /// Chooses the ghosts for the current fluid positions and resizes the ghost rows.
  /// `skins` holds the skin of every fluid row [m].
  void select(ParticleSet& ps, const WallSet& walls, const std::vector<double>& skins,
              const GhostOptions& opt);
  /// Refreshes every ghost row from its source (after the fluid state or a hull pose changed).
  /// With `update_shares` false the hull images keep the shares of the last update, so that
  /// the stages of one Runge-Kutta step see one set of images.
  void refresh(ParticleSet& ps, const WallSet& walls, const GhostOptions& opt,
               bool update_shares = true);
  /// The ghosts and their sources (row n_fluid + g is ghosts()[g]).
  const std::vector<GhostRef>& ghosts() const { return refs_; }
  /// Ghost rows that count (mass > 0) at the last refresh.
  std::size_t activeCount(const ParticleSet& ps) const;

 private:
  /// Share of hull image (gx, gy) of ghost r that counts at the current positions and pose.
  static double weight(const ParticleSet& ps, const WallSet& walls, const GhostRef& r, double gx,
                       double gy, double band);
  std::vector<GhostRef> refs_;
  std::vector<double> shares_;  // share of each ghost that counts (1 for fixed walls)
};

}  // namespace slamsph::fluid
