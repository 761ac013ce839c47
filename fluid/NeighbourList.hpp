#pragma once
/// @file NeighbourList.hpp
/// Verlet neighbour list over a cell grid, for particles of varying smoothing length.

#include <cstdint>
#include <utility>
#include <vector>

#include "fluid/CellGrid.hpp"
#include "fluid/ParticleSet.hpp"

namespace slamsph::fluid {

/// Full (both-direction) Verlet list in compressed-row form: for each fluid row i, every row j
/// (fluid or ghost) with |x_i − x_j| < 2·max(h_i, h_j) + (s_i + s_j)/2 at build time, where s_k
/// is the skin of row k (one value for all rows, or one per row: see FluidSolver's
/// velocity-scaled skin).
///
/// Rows are binned into levels of smoothing length (factor 2 apart), each with its own cell
/// grid of cell size 2·h_max(level) + s_max(level), so a graded layout (h_i = 1.03^i·h0) keeps
/// the search linear. The list stays valid while no row k has moved more than s_k/2 since the
/// build: two rows then approach by less than (s_i + s_j)/2 (the safe form of Oger et al. 2006
/// criterion (27)).
class NeighbourList {
 public:
  /// Builds the list for rows [0, ps.fluidCount()) against all rows of ps, one skin for all.
  void build(const ParticleSet& ps, double skin);
  /// As above with a skin per row (`skins.size() == ps.size()`) [m].
  void build(const ParticleSet& ps, std::vector<double> skins);
  /// As above, keeping a pair only when the classes of its rows (`pair_class`, one per row of
  /// ps; LevelBuffers' mass classes) differ by one at most, or, where the neighbour's row is
  /// `exact_from` or above (buffer rows), are equal; null keeps every pair. The pointer must
  /// stay valid until the next build.
  void build(const ParticleSet& ps, std::vector<double> skins, const std::vector<int>* pair_class,
             std::size_t exact_from);
  /// Hands the skins of the last build over (for their storage); the list must then be rebuilt
  /// before it is used again.
  std::vector<double> releaseSkins() { return std::move(s_built_); }
  /// True when some row k has moved more than s_k/2 since the build, or rows were added; with
  /// `dt_ahead` > 0, also when it would do so after moving a further dt_ahead·|v_k|.
  bool needsRebuild(const ParticleSet& ps, double dt_ahead = 0.0) const;

  /// First entry of row i in neighbours().
  const std::vector<std::uint32_t>& offsets() const { return offsets_; }
  /// Neighbour row indices.
  const std::vector<std::uint32_t>& neighbours() const { return nbr_; }
  /// Number of (directed) entries in the list.
  std::size_t entries() const { return nbr_.size(); }
  /// Number of builds so far.
  long builds() const { return builds_; }
  /// The largest skin of the last build [m].
  double skin() const { return skin_; }
  /// The skin of every row at the last build [m].
  const std::vector<double>& builtSkins() const { return s_built_; }
  /// Positions x of every row at the last build [m].
  const std::vector<double>& builtX() const { return x_built_; }
  /// Positions y of every row at the last build [m].
  const std::vector<double>& builtY() const { return y_built_; }

 private:
  /// Sorts the rows into levels of h (a factor 2 apart) and builds each level's cell grid.
  void buildLevels(const ParticleSet& ps);
  /// Fills the list row by row from the level grids (one static block per thread).
  void fillRows(const ParticleSet& ps);
  struct Level {
    double h_max = 0.0;
    double s_max = 0.0;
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
  std::vector<double> x_built_, y_built_, s_built_;
  std::vector<std::vector<std::uint32_t>> parts_;  // rows of the blocks after the first
  std::vector<std::size_t> parts_used_;            // entries used in each part
  std::vector<int> level_of_;                      // h level of each row (scratch)
  const std::vector<int>* pair_class_ = nullptr;   // pairs kept only within a class, if set
  std::size_t exact_from_ = 0;                     // rows from here pair within their class only
  double skin_ = 0.0;
  long builds_ = 0;
};

}  // namespace slamsph::fluid
