#include "fluid/ParticleRefinement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "fluid/ShepardEvaluator.hpp"

namespace slamsph::fluid {

namespace {

struct Row {
  double x, y, vx, vy, rho, h, m;
  std::int64_t id;
  double target;       // target h at the row's place before the pass [m]
  FieldSlopes slopes;  // for the children of a split (zero: they copy the row)
  bool child = false;  // made by a split in this pass
};

Row rowOf(const ParticleSet& ps, std::size_t i, double target, std::span<const FieldSlopes> s) {
  return {ps.x[i], ps.y[i], ps.vx[i], ps.vy[i], ps.rho[i],
          ps.h[i], ps.m[i], ps.id[i], target,   s.empty() ? FieldSlopes{} : s[i]};
}

/// Row r's fields moved by δ = (dx, dy) along its slopes: ρ + ∇ρ·δ, and v + S·δ with S the
/// symmetric part of ∇v (the strain rate). The rotation part is left out: with it the four
/// children would carry a spin m·(Δx/4)²·ω that the parent does not have.
void reconstruct(Row& r, double dx, double dy) {
  const FieldSlopes& s = r.slopes;
  const double sxy = 0.5 * (s.vx[1] + s.vy[0]);
  r.rho += s.rho[0] * dx + s.rho[1] * dy;
  r.vx += s.vx[0] * dx + sxy * dy;
  r.vy += sxy * dx + s.vy[1] * dy;
}

bool clearOfWalls(const WallSet& walls, double x, double y, double margin) {
  return !walls.mayCross(x, y, margin);
}

/// Splits `r` into four until each child is within split_above of `target`, appending to out.
/// Returns the number of splits made.
std::size_t splitInto(const Row& r, const WallSet& walls, const RefinementParams& prm,
                      std::int64_t& family, std::vector<Row>& out) {
  const double hn = naturalH(r.m, prm);
  if (!(hn > prm.split_above * r.target)) {
    out.push_back(r);
    return 0;
  }
  const double dx = hn / prm.h_over_dx, q = 0.25 * dx;
  const double ox[4] = {-q, q, -q, q}, oy[4] = {-q, -q, q, q};
  // A child nearer a wall or hull than the clearance is moved to it along the wall's normal
  // (a coarse particle beside a hull must split too); where that fails, the split is not done.
  const double margin = prm.wall_clearance * 0.5 * dx;  // the children's own Δx is dx/2
  double cx[4], cy[4];
  for (int c = 0; c < 4; ++c) {
    cx[c] = r.x + ox[c];
    cy[c] = r.y + oy[c];
    if (!clearOfWalls(walls, cx[c], cy[c], margin) && !walls.moveClear(cx[c], cy[c], margin)) {
      out.push_back(r);
      return 0;
    }
  }
  std::size_t splits = 1;
  const std::int64_t next_family = family++;
  for (int c = 0; c < 4; ++c) {
    Row child = r;
    child.x = cx[c];
    child.y = cy[c];
    reconstruct(child, ox[c], oy[c]);
    child.m = 0.25 * r.m;  // exact in binary: four children sum to the parent's mass
    child.id = kChildId + 4 * next_family + c;
    child.child = true;
    splits += splitInto(child, walls, prm, family, out);
  }
  return splits;
}

/// Points binned by square cells, for searches within one cell of a point.
class PointHash {
 public:
  explicit PointHash(double cell) : cell_(cell) {}
  /// Adds the point (x, y) with its tag.
  void add(double x, double y, std::size_t tag) { cells_[key(x, y)].push_back({x, y, tag}); }
  /// Calls f(x, y, tag) for the points of the 3 × 3 cells about (x, y) (a point may come twice
  /// where two cells share a hash key; the callers' tests do not mind).
  template <class F>
  void forNear(double x, double y, F&& f) const {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const auto it = cells_.find(key(x + dx * cell_, y + dy * cell_));
        if (it == cells_.end()) continue;
        for (const Point& q : it->second)
          f(q.x, q.y, q.tag);
      }
    }
  }

 private:
  struct Point {
    double x, y;
    std::size_t tag;
  };
  std::int64_t key(double x, double y) const {
    const auto ix = static_cast<std::int64_t>(std::floor(x / cell_));
    const auto iy = static_cast<std::int64_t>(std::floor(y / cell_));
    return ix * 73856093LL ^ iy * 19349663LL;
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<Point>> cells_;
};

/// Pairs the merge candidates: partner[k] = index (into `cand`) of k's partner, or −1.
std::vector<std::ptrdiff_t> pairCandidates(const ParticleSet& ps,
                                           const std::vector<std::size_t>& cand,
                                           const RefinementParams& prm) {
  double size = 0.0;
  for (const std::size_t i : cand)
    size = std::max(size, 1.5 * naturalH(ps.m[i], prm) / prm.h_over_dx);
  PointHash hash(size);
  for (std::size_t k = 0; k < cand.size(); ++k)
    hash.add(ps.x[cand[k]], ps.y[cand[k]], k);
  std::vector<std::ptrdiff_t> partner(cand.size(), -1);
  for (std::size_t k = 0; k < cand.size(); ++k) {
    if (partner[k] >= 0) continue;
    const std::size_t i = cand[k];
    const double reach = 1.5 * naturalH(ps.m[i], prm) / prm.h_over_dx;
    double best = reach * reach;
    std::ptrdiff_t best_k = -1;
    hash.forNear(ps.x[i], ps.y[i], [&](double x, double y, std::size_t l) {
      const double ratio = ps.m[cand[l]] / ps.m[i];
      if (l == k || partner[l] >= 0 || ratio > 1.5 || ratio < 1.0 / 1.5) return;
      const double d2 = (x - ps.x[i]) * (x - ps.x[i]) + (y - ps.y[i]) * (y - ps.y[i]);
      const auto tag = static_cast<std::ptrdiff_t>(l);
      // Nearest first; at equal distance the lower index, so the choice is reproducible.
      if (d2 < best || (d2 == best && best_k >= 0 && tag < best_k)) {
        best = d2;
        best_k = tag;
      }
    });
    if (best_k >= 0) {
      partner[k] = best_k;
      partner[static_cast<std::size_t>(best_k)] = static_cast<std::ptrdiff_t>(k);
    }
  }
  return partner;
}

/// The merges to do: other[i] is, for the first row of an accepted pair, the other row, −2 for
/// the second row (dropped), −1 otherwise. A merged particle must not land on another one: two
/// pairs that cross (the diagonals of a square of four) would put theirs on one spot, and a pair
/// that straddles a third particle would put it on that one. So a merge whose centre lies within
/// half its spacing of another row (other than the pair) or of a merged centre accepted before,
/// or nearer a wall than the clearance, is not done.
std::vector<std::ptrdiff_t> acceptMerges(const ParticleSet& ps,
                                         const std::vector<std::size_t>& cand,
                                         const std::vector<std::ptrdiff_t>& partner,
                                         const WallSet& walls, const RefinementParams& prm) {
  const std::size_t n = ps.fluidCount();
  std::vector<std::ptrdiff_t> other(n, -1);
  if (cand.empty()) return other;
  double cell = 0.0;
  for (const std::size_t i : cand)
    cell = std::max(cell, naturalH(2.0 * ps.m[i], prm) / prm.h_over_dx);
  // Only the rows that a merged centre can be near: within a cell of the candidates' box.
  double x_lo = ps.x[cand[0]], x_hi = x_lo, y_lo = ps.y[cand[0]], y_hi = y_lo;
  for (const std::size_t i : cand) {
    x_lo = std::min(x_lo, ps.x[i]);
    x_hi = std::max(x_hi, ps.x[i]);
    y_lo = std::min(y_lo, ps.y[i]);
    y_hi = std::max(y_hi, ps.y[i]);
  }
  PointHash rows(cell), centres(cell);
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.x[i] >= x_lo - cell && ps.x[i] <= x_hi + cell && ps.y[i] >= y_lo - cell &&
        ps.y[i] <= y_hi + cell) {
      rows.add(ps.x[i], ps.y[i], i);
    }
  }
  for (std::size_t k = 0; k < cand.size(); ++k) {
    if (partner[k] < 0 || static_cast<std::size_t>(partner[k]) < k) continue;
    const std::size_t a = cand[k], b = cand[static_cast<std::size_t>(partner[k])];
    const double m = ps.m[a] + ps.m[b];
    const double x = (ps.m[a] * ps.x[a] + ps.m[b] * ps.x[b]) / m;
    const double y = (ps.m[a] * ps.y[a] + ps.m[b] * ps.y[b]) / m;
    const double dx = naturalH(m, prm) / prm.h_over_dx;
    if (!clearOfWalls(walls, x, y, prm.wall_clearance * dx)) continue;
    bool crowded = false;
    const double r2 = 0.25 * dx * dx;  // (half the spacing)²
    auto near = [&](double ox, double oy) {
      return (ox - x) * (ox - x) + (oy - y) * (oy - y) < r2;
    };
    centres.forNear(x, y, [&](double ox, double oy, std::size_t) { crowded |= near(ox, oy); });
    rows.forNear(x, y, [&](double ox, double oy, std::size_t j) {
      crowded |= j != a && j != b && near(ox, oy);
    });
    if (crowded) continue;
    centres.add(x, y, k);
    other[a] = static_cast<std::ptrdiff_t>(b);
    other[b] = -2;
  }
  return other;
}

/// The merged particle of rows a and b (mass, linear momentum and volume kept).
Row mergedRow(const Row& ra, const Row& rb) {
  Row r;
  r.m = ra.m + rb.m;
  r.x = (ra.m * ra.x + rb.m * rb.x) / r.m;
  r.y = (ra.m * ra.y + rb.m * rb.y) / r.m;
  r.vx = (ra.m * ra.vx + rb.m * rb.vx) / r.m;
  r.vy = (ra.m * ra.vy + rb.m * rb.vy) / r.m;
  r.rho = r.m / (ra.m / ra.rho + rb.m / rb.rho);
  r.h = 0.0;  // set by the caller
  r.id = std::min(ra.id, rb.id);
  r.target = 0.5 * (ra.target + rb.target);
  return r;
}

}  // namespace

RefinementInputs refinementInputs(const ParticleSet& ps, const NeighbourList& nl,
                                  std::span<const double> target_h, const RefinementParams& prm,
                                  double surface_sum) {
  const std::size_t n = ps.fluidCount();
  RefinementInputs in{std::vector<char>(n, 0), std::vector<FieldSlopes>(n)};
  const std::vector<std::uint32_t>& off = nl.offsets();
  const std::vector<std::uint32_t>& nbr = nl.neighbours();
  const ShepardEvaluator shepard{ps.x.data(), ps.y.data(), ps.rho.data(),
                                 ps.h.data(), ps.m.data(), nullptr};
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double hn = naturalH(ps.m[i], prm);
    if (hn > prm.split_above * target_h[i]) {
      const double reach = std::sqrt(2.0) * 0.25 * hn / prm.h_over_dx;
      in.slopes[i] = limitedSlopes(ps, nl, i, reach);
    } else if (hn < prm.merge_below * target_h[i]) {
      double sum = shepard.begin(i);
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k)
        shepard.pair(i, nbr[k], sum);
      in.may_merge[i] = sum >= surface_sum;
    }
  }
  return in;
}

RefinementStats refineParticles(ParticleSet& ps, std::span<const double> target_h,
                                std::span<const char> may_merge, const WallSet& walls,
                                const RefinementParams& prm, std::span<const FieldSlopes> slopes,
                                const TargetAt& child_target) {
  const std::size_t n = ps.fluidCount();
  if (target_h.size() < n || may_merge.size() < n || (!slopes.empty() && slopes.size() < n)) {
    throw std::invalid_argument(
        "refineParticles: a target h and a merge flag (and slopes, if any) per fluid row");
  }
  std::int64_t next_family = 0;  // above every present one
  for (std::size_t i = 0; i < n; ++i)
    next_family = std::max(next_family, splitFamily(ps.id[i]) + 1);

  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < n; ++i) {
    if (may_merge[i] && naturalH(ps.m[i], prm) < prm.merge_below * target_h[i]) cand.push_back(i);
  }
  const std::vector<std::ptrdiff_t> other =
      acceptMerges(ps, cand, pairCandidates(ps, cand, prm), walls, prm);
  RefinementStats st;
  std::vector<Row> out;
  out.reserve(n + n / 8);
  for (std::size_t i = 0; i < n; ++i) {
    if (other[i] == -2) continue;
    if (other[i] >= 0) {
      const auto b = static_cast<std::size_t>(other[i]);
      out.push_back(mergedRow(rowOf(ps, i, target_h[i], {}), rowOf(ps, b, target_h[b], {})));
      ++st.merges;
      continue;
    }
    st.splits += splitInto(rowOf(ps, i, target_h[i], slopes), walls, prm, next_family, out);
  }
  for (Row& r : out) {
    const double hn = naturalH(r.m, prm);
    const double t = r.child && child_target ? child_target(r.x, r.y) : r.target;
    const double h = std::clamp(t, hn, prm.stretch * hn);
    st.resized += h != r.h ? 1 : 0;
    r.h = h;
  }
  if (st.splits == 0 && st.merges == 0) {  // the same rows: only h may change
    for (std::size_t i = 0; i < n; ++i)
      ps.h[i] = out[i].h;
    return st;
  }
  ParticleSet next;
  for (const Row& r : out)
    next.addFluid(r.x, r.y, r.vx, r.vy, r.rho, r.h, r.m, r.id);
  ps = std::move(next);
  return st;
}

namespace {

double splitRows(double hn, double x, double y, const TargetAt& target, const RefinementParams& prm,
                 int depth);

/// Rows that a row of natural h `hn` at (x, y) becomes in one pass towards the target `t` of
/// the row it came from (a pass splits the children on by their parent's target), each then
/// read again at its own place as the next pass does.
double cascadeRows(double hn, double x, double y, double t, const TargetAt& target,
                   const RefinementParams& prm, int depth) {
  if (!(hn > prm.split_above * t)) return splitRows(hn, x, y, target, prm, depth - 1);
  const double q = 0.25 * hn / prm.h_over_dx;
  double n = 0.0;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0})
      n += cascadeRows(0.5 * hn, x + sx * q, y + sy * q, t, target, prm, depth);
  }
  return n;
}

/// Rows that one row of natural h `hn` at (x, y) becomes by rowsOnceSplit's rule; `depth`
/// bounds the passes (a target of zero or below would split without end).
double splitRows(double hn, double x, double y, const TargetAt& target, const RefinementParams& prm,
                 int depth) {
  const double t = target(x, y);
  if (depth <= 0 || !(hn > prm.split_above * t)) return 1.0;
  return cascadeRows(hn, x, y, t, target, prm, depth);
}

}  // namespace

double rowsOnceSplit(const ParticleSet& ps, const TargetAt& target,
                     const RefinementParams& params) {
  constexpr int kMaxLevels = 12;  // passes: far beyond any zone's h over a lattice's
  double n = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i)
    n += splitRows(naturalH(ps.m[i], params), ps.x[i], ps.y[i], target, params, kMaxLevels);
  return n;
}

}  // namespace slamsph::fluid
