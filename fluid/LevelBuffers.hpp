#pragma once
/// @file LevelBuffers.hpp
/// Buffer rows at the fronts of adaptive refinement, after the parent/child buffers of Chiron,
/// Oger, de Leffe & Le Touzé (2018): no pair of the equations spans two levels of resolution.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fluid/GhostBuilder.hpp"
#include "fluid/HydrostaticReference.hpp"
#include "fluid/NeighbourList.hpp"
#include "fluid/ParticleSet.hpp"
#include "fluid/TaitEos.hpp"

namespace slamsph::fluid {

/// The finest level of the refinement lattices.
struct LevelBufferParams {
  double m_ref = 0.0;   ///< mass of a particle of the finest level, ρ0·Δx_ref² [kg/m]
  double dx_ref = 0.0;  ///< its lattice spacing Δx_ref; the level k above has 2^k·Δx_ref [m]
};

/// A buffer row that stands for one of the four children of a coarse particle's split.
struct BufferChild {
  std::uint32_t source;  ///< the coarse fluid row
  double ox, oy;         ///< offset from it, (±1, ±1)·a/4 with a = √(m/ρ0) [m]
};

/// Buffer rows that complete each level where it meets another.
///
/// Where the spacing steps by a factor 2 (a split or merge front), the symmetric pressure term
/// (26) pushes rows that should feel nothing, in proportion to the pressure: Σ_j V_j ∇W_ij ≠ 0
/// on both sides. Here every fluid row has a mass class, c = round(log₂(m/m_ref)): a split
/// goes down two classes (a level), a merged pair sits one class above its members. Two fluid
/// rows pair when their classes differ by one at most (a merged pair meets both its levels
/// directly, a spacing ratio of √2), never across a whole level. Each class is completed
/// across a front by buffer rows, which carry no state of their own, are refreshed from the
/// fluid at every evaluation and pair only with rows of their own class:
/// - **children** of a row p that has a fluid neighbour two classes finer: the four particles
///   its split would make (Feldman & Bonet 2007's square), at ±a/4 about p (a = √(m_p/ρ0)),
///   each with m_p/4 and h_p/2, p's velocity, density and dynamic pressure P − p_h (along
///   p's limited slopes instead, the Zhao case read 0.5 points further from the static
///   layout: docs/refinement.md);
/// - **parents** of rows that have a fluid neighbour two classes coarser: the rows of one class
///   that one split made (their family, ParticleRefinement's splitFamily) stand for the
///   particle they came from, one row at their mass centre, with their summed mass and
///   momentum, the density that keeps their volume, the volume-weighted mean dynamic pressure
///   and twice their mean h. A family that lost members to merges gives a lighter parent,
///   beside the merged row that the coarse rows see directly. A row no split made (the
///   initial layout) is grouped with the others of its class in its cell of the next level's
///   lattice, [j·Δx', (j+1)·Δx'): the nested lattices of the refinement.
///
/// The buffer rows are chosen at each list build from the list of every pair (`select`), with
/// their sources fixed until the next build (they move with them, within the sources' skins).
/// A pair of a fluid row and a buffer row acts on the fluid row only, so the pair sums no longer
/// keep momentum exactly across a front. Buffer rows get no ghosts: a front that meets a wall
/// leaves that level's kernel short there.
class LevelBuffers {
 public:
  /// Chooses the buffer rows of the fluid rows of `ps` from the list `nl` of every pair, and
  /// the class of every row (fluid, ghost: its source's, buffer).
  void select(const ParticleSet& ps, const NeighbourList& nl, const std::vector<GhostRef>& ghosts,
              const LevelBufferParams& prm);
  /// Number of buffer rows.
  std::size_t size() const { return children_.size() + parent_first_.size() - 1; }
  /// Writes the buffer rows into ps's rows from `first` on, from the present fluid state.
  void refresh(ParticleSet& ps, std::size_t first, const HydrostaticReference& hydro,
               const TaitEos& eos) const;
  /// Appends the skins of the buffer rows to those of the fluid and ghost rows: a child's is
  /// its source's, a parent's the largest of its members' [m].
  void appendSkins(std::vector<double>& skins) const;
  /// Mass class of every row: fluid, ghosts, buffers (NeighbourList's pair classes).
  const std::vector<int>& classes() const { return classes_; }
  /// Mass class round(log₂(m/m_ref)) of a fluid particle of mass m.
  static int massClass(double m, double m_ref);

 private:
  /// The parent rows, from `first` on.
  void refreshParents(ParticleSet& ps, std::size_t first, const HydrostaticReference& hydro,
                      const TaitEos& eos) const;
  std::vector<BufferChild> children_;
  std::vector<std::uint32_t> parent_first_{0};  // members of parent q: [first[q], first[q+1])
  std::vector<std::uint32_t> parent_members_;
  std::vector<int> classes_;
};

}  // namespace slamsph::fluid
