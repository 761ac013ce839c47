#pragma once
/// @file NeighbourList.hpp
/// Verlet neighbour list over a cell grid, for particles of varying smoothing length.

#include <cstdint>
#include <vector>

#include "fluid/CellGrid.hpp"
#include "fluid/ParticleSet.hpp"

namespace slamsph::fluid {

/// Full (both-direction) Verlet list in compressed-row form: for each fluid row i, every row j
/// (fluid or ghost) with |x_i − x_j| < 2·max(h_i, h_j) + skin at build time.
///
/// Rows are binned into levels of smoothing length (factor 2 apart), each with its own cell
/// grid of cell size 2·h_max(level) + skin, so a graded layout (h_i = 1.03^i·h0) keeps the
/// search linear. The list stays valid while no row has moved more than skin/2 since the build
/// (the safe form of Oger et al. 2006 criterion (27)).
class NeighbourList {
 public:
  /// Builds the list for rows [0, ps.fluidCount()) against all rows of ps.
  void build(const ParticleSet& ps, double skin);
  /// True when some row has moved more than skin/2 since the build, or rows were added.
  bool needsRebuild(const ParticleSet& ps) const;

  /// First entry of row i in neighbours().
  const std::vector<std::uint32_t>& offsets() const { return offsets_; }
  /// Neighbour row indices.
  const std::vector<std::uint32_t>& neighbours() const { return nbr_; }
  /// Number of (directed) entries in the list.
  std::size_t entries() const { return nbr_.size(); }
  /// Number of builds so far.
  long builds() const { return builds_; }
  /// The skin of the last build [m].
  double skin() const { return skin_; }
  /// Positions x of every row at the last build [m].
  const std::vector<double>& builtX() const { return x_built_; }
  /// Positions y of every row at the last build [m].
  const std::vector<double>& builtY() const { return y_built_; }

 private:
  struct Level {
    double h_max = 0.0;
    std::vector<std::uint32_t> members;
    CellGrid grid;
  };
  /// Writes the neighbours of row i into buf from position `used` on (growing buf as needed);
  /// returns the new end.
  std::size_t appendNeighbours(const ParticleSet& ps, std::uint32_t i,
                               std::vector<std::uint32_t>& buf, std::size_t used) const;

  std::vector<Level> levels_;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> nbr_;
  std::vector<double> x_built_, y_built_;
  std::vector<std::vector<std::uint32_t>> parts_;  // per-thread rows of the last build
  std::vector<std::size_t> parts_used_;            // entries used in each part
  std::vector<int> level_of_;                      // h level of each row (scratch)
  double skin_ = 0.0;
  long builds_ = 0;
};

}  // namespace slamsph::fluid
