#include "fluid/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

namespace slamsph::fluid {

template <class Visit>
void NeighbourList::visitCandidates(const ParticleSet& ps, std::uint32_t i, Visit&& visit) const {
  const double xi = ps.x[i], yi = ps.y[i], hi = ps.h[i];
  for (const Level& lv : levels_) {
    if (lv.grid.empty()) continue;
    const double reach = 2.0 * std::max(hi, lv.h_max) + skin_;
    const int cx0 = lv.grid.column(xi - reach), cx1 = lv.grid.column(xi + reach);
    const int cy0 = lv.grid.row(yi - reach), cy1 = lv.grid.row(yi + reach);
    const auto& sorted = lv.grid.sorted();
    for (int cy = cy0; cy <= cy1; ++cy) {
      for (int cx = cx0; cx <= cx1; ++cx) {
        const std::uint32_t e = lv.grid.cellEnd(cx, cy);
        for (std::uint32_t s = lv.grid.cellBegin(cx, cy); s < e; ++s) {
          const std::uint32_t j = sorted[s];
          if (j == i) continue;
          const double dx = xi - ps.x[j], dy = yi - ps.y[j];
          const double cut = 2.0 * std::max(hi, ps.h[j]) + skin_;
          if (dx * dx + dy * dy < cut * cut) visit(j);
        }
      }
    }
  }
}

void NeighbourList::build(const ParticleSet& ps, double skin) {
  skin_ = skin;
  ++builds_;
  const std::size_t n_rows = ps.size();
  const std::size_t n_fluid = ps.fluidCount();

  // Levels of smoothing length, a factor 2 apart.
  double h_min = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n_rows; ++k)
    h_min = std::min(h_min, ps.h[k]);
  std::vector<int> level_of(n_rows, 0);
  int n_levels = 1;
  for (std::size_t k = 0; k < n_rows; ++k) {
    level_of[k] = std::min(30, static_cast<int>(std::floor(std::log2(ps.h[k] / h_min))));
    n_levels = std::max(n_levels, level_of[k] + 1);
  }
  levels_.assign(static_cast<std::size_t>(n_levels), Level{});
  for (std::size_t k = 0; k < n_rows; ++k) {
    Level& lv = levels_[static_cast<std::size_t>(level_of[k])];
    lv.members.push_back(static_cast<std::uint32_t>(k));
    lv.h_max = std::max(lv.h_max, ps.h[k]);
  }
  for (Level& lv : levels_) {
    lv.grid.build(ps.x, ps.y, lv.members, 2.0 * lv.h_max + skin_);
  }

  // One pass: each thread fills the rows of its static block into its own buffer; the blocks
  // are then concatenated in row order, so the list is the same whatever the thread count.
  offsets_.assign(n_fluid + 1, 0);
  std::vector<std::vector<std::uint32_t>>& parts = parts_;  // kept: no allocation once warm
#pragma omp parallel
  {
#pragma omp single
    parts.resize(static_cast<std::size_t>(omp_get_num_threads()));
    std::vector<std::uint32_t>& mine = parts[static_cast<std::size_t>(omp_get_thread_num())];
    mine.clear();
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n_fluid; ++i) {
      const std::size_t before = mine.size();
      visitCandidates(ps, static_cast<std::uint32_t>(i),
                      [&mine](std::uint32_t j) { mine.push_back(j); });
      offsets_[i + 1] = static_cast<std::uint32_t>(mine.size() - before);
    }
  }
  for (std::size_t i = 0; i < n_fluid; ++i)
    offsets_[i + 1] += offsets_[i];
  nbr_.resize(offsets_[n_fluid]);
  std::size_t at = 0;
  for (const auto& part : parts) {
    std::copy(part.begin(), part.end(), nbr_.begin() + static_cast<std::ptrdiff_t>(at));
    at += part.size();
  }
  x_built_ = ps.x;
  y_built_ = ps.y;
}

bool NeighbourList::needsRebuild(const ParticleSet& ps) const {
  if (ps.size() != x_built_.size() || builds_ == 0) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const std::size_t n = ps.size();
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved)
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = ps.x[k] - x_built_[k], dy = ps.y[k] - y_built_[k];
    moved = moved || (dx * dx + dy * dy > limit2) || !(dx * dx + dy * dy >= 0.0);
  }
  return moved;
}

}  // namespace slamsph::fluid
