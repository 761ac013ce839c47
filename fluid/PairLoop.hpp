#pragma once
/// @file PairLoop.hpp
/// The one pair loop of the code, templated on an evaluator (HOOMD-blue style).

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "fluid/NeighbourList.hpp"

namespace slamsph::fluid {

/// Three pair sums of one row (WcsphEvaluator: dρ/dt, a_x, a_y).
struct PairSums {
  double s0 = 0.0;  ///< first sum
  double s1 = 0.0;  ///< second sum
  double s2 = 0.0;  ///< third sum
};

/// Runs `ev` over every fluid row i and its Verlet neighbours j, in gather form: each row's
/// sum is accumulated by one thread in list order, so results do not depend on the thread
/// count. An evaluator provides `Acc begin(i)`, `void pair(i, j, Acc&)` and `void end(i, Acc&)`.
template <class Evaluator>
void forEachPair(const NeighbourList& nl, std::size_t n_fluid, const Evaluator& ev) {
  const std::uint32_t* off = nl.offsets().data();
  const std::uint32_t* nbr = nl.neighbours().data();
#pragma omp parallel for schedule(dynamic, 512)
  for (std::size_t i = 0; i < n_fluid; ++i) {
    auto acc = ev.begin(i);
    const std::uint32_t e = off[i + 1];
    for (std::uint32_t k = off[i]; k < e; ++k)
      ev.pair(i, nbr[k], acc);
    ev.end(i, acc);
  }
}

/// Lanes of the vectorised pair loop: 8 doubles fill one AVX-512 register or two AVX2 ones.
inline constexpr std::uint32_t kLanes = 8;

/// forEachPair for evaluators whose pair term is a pure, branch-free function of row i and one
/// slot of a batch of neighbours: `Row row(i)`, `void load(Batch&, slot, j)`, `void
/// loadPadding(Batch&, slot, j)` (j with no effect), `PairSums pair(const Row&, const Batch&,
/// slot)` and `void end(i, const Row&, const PairSums&)`, with `Evaluator::Batch::kSize` slots. The
/// neighbours of a row are first copied into the batch (structure of arrays, contiguous), then the
/// pair terms run over it vectorised (`omp simd`): gathering straight from the particle arrays
/// would cost more than the arithmetic it feeds. The partial sums are combined in an order fixed by
/// the compiled code and the row length, so results still do not depend on the thread count.
template <class Evaluator>
void forEachPairSimd(const NeighbourList& nl, std::size_t n_fluid, const Evaluator& ev) {
  using Batch = typename Evaluator::Batch;
  const std::uint32_t* off = nl.offsets().data();
  const std::uint32_t* nbr = nl.neighbours().data();
#pragma omp parallel
  {
    Batch batch;
    // Static blocks of rows: each thread keeps its half of the particles (and most of their
    // neighbours) in its own cache; rows cost about the same, so the load stays balanced.
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n_fluid; ++i) {
      const auto ri = ev.row(i);
      // One partial sum per lane, added up once per row in lane order.
      alignas(64) double a0[kLanes] = {}, a1[kLanes] = {}, a2[kLanes] = {};
      const std::uint32_t e = off[i + 1];
      for (std::uint32_t k = off[i]; k < e; k += Batch::kSize) {
        const std::uint32_t m = std::min<std::uint32_t>(Batch::kSize, e - k);
        for (std::uint32_t l = 0; l < m; ++l)
          ev.load(batch, l, nbr[k + l]);
        // Whole vectors only: the slots up to the next multiple of kLanes hold a copy of the
        // last neighbour with zero mass, which adds exactly nothing.
        const std::uint32_t padded = (m + kLanes - 1) / kLanes * kLanes;
        for (std::uint32_t l = m; l < padded; ++l)
          ev.loadPadding(batch, l, nbr[k + m - 1]);
        for (std::uint32_t v = 0; v < padded; v += kLanes) {
#pragma omp simd
          for (std::uint32_t l = 0; l < kLanes; ++l) {
            const PairSums c = ev.pair(ri, batch, v + l);
            a0[l] += c.s0;
            a1[l] += c.s1;
            a2[l] += c.s2;
          }
        }
      }
      double s0 = 0.0, s1 = 0.0, s2 = 0.0;
      for (std::uint32_t l = 0; l < kLanes; ++l) {
        s0 += a0[l];
        s1 += a1[l];
        s2 += a2[l];
      }
      ev.end(i, ri, PairSums{s0, s1, s2});
    }
  }
}

}  // namespace slamsph::fluid
