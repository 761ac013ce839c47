#pragma once
/// @file ParticleRefinement.hpp
/// Particle splitting and merging so that each particle's smoothing length follows a target
/// field (RefinementField.hpp): adaptive particle refinement in the manner of Feldman & Bonet
/// (2007) and Vacondio et al. (2013), without the parent/child buffers of Chiron et al. (2018).

#include <cmath>
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "fluid/LimitedSlopes.hpp"
#include "fluid/NeighbourList.hpp"
#include "fluid/ParticleSet.hpp"
#include "fluid/WallSet.hpp"

namespace slamsph::fluid {

/// When a particle splits or merges, and how far from walls the result must be.
struct RefinementParams {
  /// Split a particle whose natural h, h_n = (h/Δx)·√(m/ρ0), exceeds this times its target [-].
  double split_above = 1.5;
  /// Merge two particles whose natural h are below this times their target [-]. Above 1/√2, so
  /// that a pair merged once (√2 times the natural h of its members) merges again where the
  /// target allows; with the defaults a split's children (h_n/2 > 0.75·target) do not merge at
  /// once, nor does a merged particle (√2·h_n < 1.05·target) split at once.
  double merge_below = 0.74;
  /// A particle's h is its target, kept within [h_n, stretch·h_n]: h follows the target
  /// between the steps of h_n a split or merge makes. Kept small: at h/Δx above about 1.5 the
  /// cubic spline lets particles pair (in the basin test, pairs 0.005 h apart at a stretch of
  /// 1.43, none closer than 0.1 h at 1.1) [-].
  double stretch = 1.1;
  double h_over_dx = 1.23;  ///< h/Δx of a particle at its natural h [-]
  double rho0 = 1000.0;     ///< reference density, for the natural h [kg/m³]
  /// A child or a merged particle must lie at least this many of its own Δx from every wall
  /// and hull (a particle never starts inside a hull). A child nearer is moved out to it along
  /// the wall's normal (WallSet::moveClear), else the split is not done; a merge is not done [-].
  double wall_clearance = 0.5;
};

/// The natural smoothing length of a particle of mass m, h_n = (h/Δx)·√(m/ρ0): the h its mass
/// stands for on a lattice [m].
inline double naturalH(double m, const RefinementParams& prm) {
  return prm.h_over_dx * std::sqrt(m / prm.rho0);
}

/// What a pass needs of the neighbourhoods (ParticleRefinement's inputs besides the targets).
struct RefinementInputs {
  /// Merge candidates that may merge: not at a free surface, their kernel sum
  /// Σ_j m_j/ρ_j W(x_ij, h_i) at least `surface_sum`; 0 for every other row.
  std::vector<char> may_merge;
  /// The slopes (limitedSlopes) of the rows that will split, over the reach of their children
  /// (|(±Δx/4, ±Δx/4)|); zero for every other row.
  std::vector<FieldSlopes> slopes;
};

/// RefinementInputs of the fluid rows of `ps` for the targets `target_h`, from the Verlet
/// neighbours `nl` (fluid and ghosts); each only for the rows that need it, row by row in
/// parallel (each row's sums in a fixed order: independent of the thread count).
RefinementInputs refinementInputs(const ParticleSet& ps, const NeighbourList& nl,
                                  std::span<const double> target_h, const RefinementParams& params,
                                  double surface_sum);

/// The target h at a point (x, y) [m] (RefinementField::targetH at the pass's time).
using TargetAt = std::function<double(double, double)>;

/// What one pass did.
struct RefinementStats {
  std::size_t splits = 0;   ///< particles split, each into four
  std::size_t merges = 0;   ///< pairs merged, each into one
  std::size_t resized = 0;  ///< rows whose h changed (towards the target)
};

/// One pass over the fluid rows of `ps`. When it splits or merges, the ghost rows are dropped and
/// the rows renumbered (rebuild ghosts and neighbours after); when it only changes some h, the
/// rows stay (rebuild the neighbours: the supports changed); otherwise `ps` is left as it was.
///
/// - **Split** (Feldman & Bonet 2007, square pattern): a row with h_n > split_above·target_h[i]
///   becomes four children at (±Δx/4, ±Δx/4) about it (Δx = h_n/h_over_dx, the world axes),
///   each with a quarter of the mass and half the natural h: the children fill the parent's
///   cell on the lattice of half the spacing. A child takes the parent's density and velocity,
///   moved to its place along the parent's `slopes` when they are given (ρ + ∇ρ·δ and v + S·δ,
///   S the strain rate, the symmetric part of ∇v: a linear reconstruction, so that a child
///   above its parent in water at rest gets the hydrostatic density of its own depth). The offsets
///   δ sum to zero, so mass, linear momentum and angular momentum about any point are kept up to
///   round-off either way (the children's mass-weighted centre is the parent, their mean velocity
///   its velocity, and Σ δ × S·δ = 0 for a symmetric S). Repeated until the children are within the
///   bound (a grandchild reuses its parent's slopes).
/// - **Merge** (Vacondio et al. 2013, pairs): rows with h_n < merge_below·target_h[i] and
///   `may_merge[i]` (the caller keeps free-surface rows out) are paired, in row order, each with
///   its nearest unpaired candidate within 1.5·Δx whose mass is within a factor 1.5; a pair
///   becomes one particle at the mass-weighted centre with the summed mass, the mass-weighted
///   velocity (linear momentum kept) and the density m/(m_a/ρ_a + m_b/ρ_b) (volume kept). The
///   pair's spin about its centre, m_a·m_b/(m_a + m_b)·r_ab × v_ab, is lost: angular
///   momentum is not kept by a merge.
/// - **Smoothing length**: every row then takes h = clamp(target, h_n, stretch·h_n), with the
///   target at its own place for a child when `child_target` is given (else at its parent's:
///   a cascade from a coarse lattice spreads one parent's target over a cell of its width) and
///   the pair's mean for a merged particle.
///
/// The four children of a split take the identifiers kChildId + 4F + k, k = 0..3, with F a
/// family number above every present one (splitFamily); a merged particle takes the smaller
/// of its pair's. The family is what LevelBuffers groups into a parent. The pass is sequential in
/// row order, so it does not depend on the thread count.
RefinementStats refineParticles(ParticleSet& ps, std::span<const double> target_h,
                                std::span<const char> may_merge, const WallSet& walls,
                                const RefinementParams& params,
                                std::span<const FieldSlopes> slopes = {},
                                const TargetAt& child_target = {});

/// Identifiers from kChildId up belong to split children (no layout numbers that high).
inline constexpr std::int64_t kChildId = std::int64_t{1} << 62;

/// The split that made the row of identifier `id` (the four children of one split share it),
/// or −1 for a row no split made.
inline std::int64_t splitFamily(std::int64_t id) {
  return id >= kChildId ? (id - kChildId) / 4 : -1;
}

/// How many fluid rows `ps` would hold once passes of refineParticles towards `target`(x, y)
/// [m], read at each row's place before every pass, had split all they split: in a pass a row
/// whose natural h exceeds split_above × its target becomes four at (±Δx/4, ±Δx/4), and these
/// split on while above that same target; the next pass reads the target at the children.
/// Merges are not counted: a row whose target is coarser counts as one, so the figure is an
/// upper bound where the zones leave fluid behind.
/// For the particle count a refined run will reach (slamsph check places the zones at the end).
double rowsOnceSplit(const ParticleSet& ps, const TargetAt& target, const RefinementParams& params);

}  // namespace slamsph::fluid
