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
};

/// Creates the ghost rows of a ParticleSet and refreshes them from their sources.
///
/// At each neighbour-list build, every fluid particle within `reach` = 2h_i + s_i (s_i its skin) of
/// a wall it faces gets one ghost per such wall, plus the doubly mirrored image at a concave corner
/// it is near to both walls of; on a hull, an image is kept only where its face is the nearest part
/// of the hull (WallSet::imageBelongs). The ghost count and sources are then fixed until the next
/// build; each Runge-Kutta stage only refreshes positions, velocities and the copied P, ρ, c, h, m.
class GhostBuilder {
 public:
  /// Chooses the ghosts for the current fluid positions and resizes the ghost rows.
  /// `skins` holds the skin of every fluid row [m].
  void select(ParticleSet& ps, const WallSet& walls, const std::vector<double>& skins,
              const GhostOptions& opt);
  /// Refreshes every ghost row from its source (after the fluid state changed).
  void refresh(ParticleSet& ps, const WallSet& walls, const GhostOptions& opt) const;
  /// The ghosts and their sources.
  const std::vector<GhostRef>& ghosts() const { return refs_; }
  /// Hull images not created at the last selection: they would fall where another face (or
  /// the fluid) is nearest, so that images never overlap and never land in the fluid.
  std::size_t dropped() const { return dropped_; }

 private:
  bool keep(const ParticleSet& ps, const WallSet& walls, std::size_t i, int first, int second);
  std::vector<GhostRef> refs_;
  std::size_t dropped_ = 0;
};

}  // namespace slamsph::fluid
