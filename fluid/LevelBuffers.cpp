#include "fluid/LevelBuffers.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "fluid/ParticleRefinement.hpp"

namespace slamsph::fluid {

namespace {
/// The parent a row of mass class `level` belongs to: its split family (kind 0, a = the
/// family), or for a row no split made, its cell (a, b) of the lattice of class `level` + 2, of
/// spacing Δx_ref·2^(level/2 + 1) (kind 1).
struct ParentKey {
  int level;
  int kind;
  std::int64_t a, b;
  auto tied() const { return std::tie(level, kind, a, b); }
  bool operator<(const ParentKey& o) const { return tied() < o.tied(); }
  bool operator==(const ParentKey& o) const { return tied() == o.tied(); }
};

ParentKey parentOf(const ParticleSet& ps, std::size_t i, int level, double dx_ref) {
  const std::int64_t family = splitFamily(ps.id[i]);
  if (family >= 0) return {level, 0, family, 0};
  const double cell = dx_ref * std::exp2(0.5 * level + 1.0);
  return {level, 1, static_cast<std::int64_t>(std::floor(ps.x[i] / cell)),
          static_cast<std::int64_t>(std::floor(ps.y[i] / cell))};
}
}  // namespace

int LevelBuffers::massClass(double m, double m_ref) {
  return static_cast<int>(std::lround(std::log2(m / m_ref)));
}

void LevelBuffers::select(const ParticleSet& ps, const NeighbourList& nl,
                          const std::vector<GhostRef>& ghosts, const LevelBufferParams& prm) {
  const std::size_t n = ps.fluidCount();
  classes_.resize(n + ghosts.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    classes_[i] = massClass(ps.m[i], prm.m_ref);
  for (std::size_t g = 0; g < ghosts.size(); ++g)
    classes_[n + g] = classes_[ghosts[g].source];
  // Which rows have a fluid neighbour one level (two classes) finer (bit 1) or coarser (bit 2).
  std::vector<unsigned char> meets(n, 0);
  const std::uint32_t* off = nl.offsets().data();
  const std::uint32_t* nbr = nl.neighbours().data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    unsigned char f = 0;
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nbr[k];
      if (j >= n) continue;
      f |= static_cast<unsigned char>(classes_[j] == classes_[i] - 2);
      f |= static_cast<unsigned char>((classes_[j] == classes_[i] + 2) << 1);
    }
    meets[i] = f;
  }
  children_.clear();
  std::vector<ParentKey> marked;
  for (std::size_t i = 0; i < n; ++i) {
    if (meets[i] & 1) {
      const double q = 0.25 * prm.dx_ref * std::sqrt(ps.m[i] / prm.m_ref);  // a/4
      const auto s = static_cast<std::uint32_t>(i);
      children_.push_back({s, -q, -q});
      children_.push_back({s, q, -q});
      children_.push_back({s, -q, q});
      children_.push_back({s, q, q});
    }
    if (meets[i] & 2) marked.push_back(parentOf(ps, i, classes_[i], prm.dx_ref));
  }
  std::sort(marked.begin(), marked.end());
  marked.erase(std::unique(marked.begin(), marked.end()), marked.end());
  // Every fluid row of a marked family or cell of its class joins that parent, in row order.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> member_of;  // (cell, row)
  for (std::size_t i = 0; i < n; ++i) {
    const ParentKey b = parentOf(ps, i, classes_[i], prm.dx_ref);
    const auto it = std::lower_bound(marked.begin(), marked.end(), b);
    if (it != marked.end() && *it == b) {
      member_of.emplace_back(static_cast<std::uint32_t>(it - marked.begin()),
                             static_cast<std::uint32_t>(i));
    }
  }
  std::stable_sort(member_of.begin(), member_of.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  parent_first_.assign(1, 0);
  parent_members_.clear();
  for (std::size_t k = 0; k < member_of.size(); ++k) {
    parent_members_.push_back(member_of[k].second);
    if (k + 1 == member_of.size() || member_of[k + 1].first != member_of[k].first) {
      parent_first_.push_back(static_cast<std::uint32_t>(parent_members_.size()));
    }
  }
  for (const BufferChild& c : children_)
    classes_.push_back(classes_[c.source] - 2);
  for (std::size_t q = 0; q + 1 < parent_first_.size(); ++q)
    classes_.push_back(classes_[parent_members_[parent_first_[q]]] + 2);
}

void LevelBuffers::refresh(ParticleSet& ps, std::size_t first, const HydrostaticReference& hydro,
                           const TaitEos& eos) const {
  const std::size_t nc = children_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < nc; ++k) {
    const BufferChild& c = children_[k];
    const std::size_t s = c.source, r = first + k;
    ps.x[r] = ps.x[s] + c.ox;
    ps.y[r] = ps.y[s] + c.oy;
    ps.vx[r] = ps.vx[s];
    ps.vy[r] = ps.vy[s];
    ps.rho[r] = ps.rho[s];
    ps.c[r] = ps.c[s];
    ps.h[r] = 0.5 * ps.h[s];
    ps.m[r] = 0.25 * ps.m[s];
    // The source's dynamic pressure, on the hydrostatic pressure at the child's height.
    ps.p[r] = ps.p[s] - hydro.pressure(ps.y[s]) + hydro.pressure(ps.y[r]);
    ps.id[r] = -1;
  }
  refreshParents(ps, first + nc, hydro, eos);
}

void LevelBuffers::refreshParents(ParticleSet& ps, std::size_t first,
                                  const HydrostaticReference& hydro, const TaitEos& eos) const {
  const std::size_t np = parent_first_.size() - 1;
#pragma omp parallel for schedule(static)
  for (std::size_t q = 0; q < np; ++q) {
    double m = 0.0, mx = 0.0, my = 0.0, mvx = 0.0, mvy = 0.0, vol = 0.0, vp = 0.0, vh = 0.0;
    for (std::uint32_t k = parent_first_[q]; k < parent_first_[q + 1]; ++k) {
      const std::size_t j = parent_members_[k];
      const double vj = ps.m[j] / ps.rho[j];
      m += ps.m[j];
      mx += ps.m[j] * ps.x[j];
      my += ps.m[j] * ps.y[j];
      mvx += ps.m[j] * ps.vx[j];
      mvy += ps.m[j] * ps.vy[j];
      vol += vj;
      vp += vj * (ps.p[j] - hydro.pressure(ps.y[j]));
      vh += vj * ps.h[j];
    }
    const std::size_t r = first + q;
    ps.x[r] = mx / m;
    ps.y[r] = my / m;
    ps.vx[r] = mvx / m;
    ps.vy[r] = mvy / m;
    ps.rho[r] = m / vol;
    ps.c[r] = eos.soundSpeed(ps.rho[r]);
    ps.h[r] = 2.0 * vh / vol;
    ps.m[r] = m;
    ps.p[r] = vp / vol + hydro.pressure(ps.y[r]);
    ps.id[r] = -1;
  }
}

void LevelBuffers::appendSkins(std::vector<double>& skins) const {
  for (const BufferChild& c : children_)
    skins.push_back(skins[c.source]);
  for (std::size_t q = 0; q + 1 < parent_first_.size(); ++q) {
    double s = 0.0;
    for (std::uint32_t k = parent_first_[q]; k < parent_first_[q + 1]; ++k)
      s = std::max(s, skins[parent_members_[k]]);
    skins.push_back(s);
  }
}

}  // namespace slamsph::fluid
