#include "fluid/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

namespace slamsph::fluid {

namespace {
/// Cell size of a level's grid over the reach 2·h_max + skin: half-size cells cut the scanned
/// candidates from ≈ 9 to ≈ 6.25 reach² per row.
constexpr double kCellOverReach = 0.5;

/// Whether rows of classes a and b pair: within one class, or, unless `exact`, one apart.
inline bool classesPair(int a, int b, bool exact) {
  const int d = a - b;
  return exact ? d == 0 : (d >= -1 && d <= 1);
}
}  // namespace

std::size_t NeighbourList::appendNeighbours(const ParticleSet& ps, std::uint32_t i,
                                            std::vector<std::uint32_t>& buf,
                                            std::size_t used) const {
  const double xi = ps.x[i], yi = ps.y[i], hi = ps.h[i], si = 0.5 * s_built_[i];
  const int* cls = pair_class_ != nullptr ? pair_class_->data() : nullptr;
  const int ci = cls != nullptr ? cls[i] : 0;
  const std::size_t exact = exact_from_;
  for (const Level& lv : levels_) {
    if (lv.grid.empty()) continue;
    const double reach = 2.0 * std::max(hi, lv.h_max) + si + 0.5 * lv.s_max;
    const int cx0 = lv.grid.column(xi - reach), cx1 = lv.grid.column(xi + reach);
    const int cy0 = lv.grid.row(yi - reach), cy1 = lv.grid.row(yi + reach);
    const std::uint32_t* sorted = lv.grid.sorted().data();
    const double* xs = lv.grid.sortedX().data();
    const double* ys = lv.grid.sortedY().data();
    const double* hs = lv.grid.sortedH().data();
    const double* ss = lv.grid.sortedSkin().data();
    for (int cy = cy0; cy <= cy1; ++cy) {
      // The cells cx0..cx1 of one grid row are one contiguous range of the sorted members.
      const std::uint32_t b = lv.grid.cellBegin(cx0, cy), e = lv.grid.cellEnd(cx1, cy);
      if (buf.size() < used + (e - b)) {
        // Grow by a quarter, not by resize()'s doubling: every element of a buffer is written,
        // so its whole size is resident memory.
        buf.reserve((used + (e - b)) * 5 / 4 + 4096);
        buf.resize(buf.capacity());
      }
      std::uint32_t* out = buf.data();
      for (std::uint32_t s = b; s < e; ++s) {
        const double dx = xi - xs[s], dy = yi - ys[s];
        const double cut = 2.0 * std::max(hi, hs[s]) + si + 0.5 * ss[s];
        // Branch-free append: every candidate is written, only an accepted one is kept.
        out[used] = sorted[s];
        used += static_cast<std::size_t>(
            (dx * dx + dy * dy < cut * cut) & (sorted[s] != i) &
            (cls == nullptr || classesPair(ci, cls[sorted[s]], sorted[s] >= exact)));
      }
    }
  }
  return used;
}

void NeighbourList::build(const ParticleSet& ps, double skin) {
  build(ps, std::vector<double>(ps.size(), skin));
}

void NeighbourList::build(const ParticleSet& ps, std::vector<double> skins) {
  build(ps, std::move(skins), nullptr, 0);
}

void NeighbourList::build(const ParticleSet& ps, std::vector<double> skins,
                          const std::vector<int>* pair_class, std::size_t exact_from) {
  pair_class_ = pair_class;
  exact_from_ = exact_from;
  s_built_ = std::move(skins);
  skin_ = 0.0;
  for (const double s : s_built_)
    skin_ = std::max(skin_, s);
  ++builds_;
  buildLevels(ps);
  fillRows(ps);
  x_built_ = ps.x;
  y_built_ = ps.y;
}

void NeighbourList::buildLevels(const ParticleSet& ps) {
  const std::size_t n_rows = ps.size();
  // Levels of smoothing length, a factor 2 apart.
  double h_min = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(min : h_min)
  for (std::size_t k = 0; k < n_rows; ++k)
    h_min = std::min(h_min, ps.h[k]);
  level_of_.resize(n_rows);
  int n_levels = 1;
#pragma omp parallel for schedule(static) reduction(max : n_levels)
  for (std::size_t k = 0; k < n_rows; ++k) {
    level_of_[k] = std::min(30, static_cast<int>(std::floor(std::log2(ps.h[k] / h_min))));
    n_levels = std::max(n_levels, level_of_[k] + 1);
  }
  levels_.resize(static_cast<std::size_t>(n_levels));  // grids and member lists keep capacity
  for (Level& lv : levels_) {
    lv.h_max = 0.0;
    lv.s_max = 0.0;
    lv.members.clear();
  }
  for (std::size_t k = 0; k < n_rows; ++k) {
    Level& lv = levels_[static_cast<std::size_t>(level_of_[k])];
    lv.members.push_back(static_cast<std::uint32_t>(k));
    lv.h_max = std::max(lv.h_max, ps.h[k]);
    lv.s_max = std::max(lv.s_max, s_built_[k]);
  }
  for (Level& lv : levels_) {
    lv.grid.build(ps.x, ps.y, ps.h, lv.members, kCellOverReach * (2.0 * lv.h_max + lv.s_max),
                  &s_built_);
  }
}

void NeighbourList::fillRows(const ParticleSet& ps) {
  const std::size_t n_fluid = ps.fluidCount();
  // One pass: each thread fills the rows of its static block into its own buffer; the blocks
  // are then concatenated in row order, so the list is the same whatever the thread count.
  offsets_.assign(n_fluid + 1, 0);
#pragma omp parallel
  {
#pragma omp single
    {
      parts_.resize(static_cast<std::size_t>(omp_get_num_threads()));  // kept: no allocation
      parts_used_.assign(parts_.size(), 0);                            // once warm
    }
    const std::size_t me = static_cast<std::size_t>(omp_get_thread_num());
    // The first block is written straight into the list; only the others need a copy, so
    // that the list is not held twice.
    std::vector<std::uint32_t>& mine = me == 0 ? nbr_ : parts_[me];
    std::size_t used = 0;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n_fluid; ++i) {
      const std::size_t before = used;
      used = appendNeighbours(ps, static_cast<std::uint32_t>(i), mine, used);
      offsets_[i + 1] = static_cast<std::uint32_t>(used - before);
    }
    parts_used_[me] = used;
  }
  for (std::size_t i = 0; i < n_fluid; ++i)
    offsets_[i + 1] += offsets_[i];
  nbr_.resize(offsets_[n_fluid]);
  std::size_t at = parts_used_[0];
  for (std::size_t t = 1; t < parts_.size(); ++t) {
    std::copy_n(parts_[t].begin(), parts_used_[t], nbr_.begin() + static_cast<std::ptrdiff_t>(at));
    at += parts_used_[t];
  }
}

bool NeighbourList::needsRebuild(const ParticleSet& ps, double dt_ahead) const {
  if (ps.size() != x_built_.size() || builds_ == 0) return true;
  const std::size_t n = ps.size();
  bool moved = false;
  const bool ahead = dt_ahead > 0.0;  // the stages test without look-ahead: no speed needed
#pragma omp parallel for schedule(static) reduction(|| : moved)
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = ps.x[k] - x_built_[k], dy = ps.y[k] - y_built_[k];
    // |moved so far| + dt_ahead·|v| > s/2, by the triangle inequality a bound on the position
    // after the look-ahead
    const double coming =
        ahead ? dt_ahead * std::sqrt(ps.vx[k] * ps.vx[k] + ps.vy[k] * ps.vy[k]) : 0.0;
    const double limit = 0.5 * s_built_[k] - coming;
    moved = moved || !(limit >= 0.0) || (dx * dx + dy * dy > limit * limit) ||
            !(dx * dx + dy * dy >= 0.0);
  }
  return moved;
}

}  // namespace slamsph::fluid
