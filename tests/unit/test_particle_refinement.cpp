/// Adaptive particle refinement: the target-h field grades as the paper's layout does and
/// follows moving zones and hulls; a split and a merge keep mass and linear momentum to
/// round-off (a split also angular momentum), children fill their parent's cell, nothing is
/// placed inside a hull or across a wall (a child too near one is moved clear, which
/// WallSet::moveClear does exactly), identifiers stay unique, and h follows the target within
/// the bounds of each particle's mass. Children follow their parent's slopes (exact for a linear
/// field) and the half-disc lattice splits into the lattice of half its spacing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "fluid/LatticeLayout.hpp"
#include "fluid/LimitedSlopes.hpp"
#include "fluid/NeighbourList.hpp"
#include "fluid/ParticleRefinement.hpp"
#include "fluid/RefinementField.hpp"
#include "tests/support/RestingWater.hpp"

using namespace slamsph::fluid;
using namespace slamsph::testing_support;
using slamsph::bodies::Vec2;

namespace {

constexpr double kH = 0.02;
constexpr double kDx = kH / 1.23;

/// n × n particles at spacing Δx from (x0, y0), random velocities (seeded).
ParticleSet block(int n, double x0, double y0, double h, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dx = h / 1.23;
  ParticleSet ps;
  std::int64_t id = 0;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      ps.addFluid(x0 + (a + 0.5) * dx, y0 + (b + 0.5) * dx, u(rng), u(rng), 1000.0 + 5.0 * u(rng),
                  h, 1000.0 * dx * dx, id++);
    }
  }
  return ps;
}

}  // namespace

TEST(RefinementField, GradesLikeTheLayoutAndFollowsItsZones) {
  RefinementZone disc;
  disc.h_m = 0.002;
  disc.radius_m = 0.1;
  disc.vx_ms = 2.0;
  const RefinementField f({disc}, 0.02, 1.03, 1.23);
  const WallSet none;
  EXPECT_DOUBLE_EQ(f.targetH(0.05, 0.0, 0.0, none), 0.002);  // inside the disc
  // Outside: h + s·d with s = (g − 1)·h/Δx, i.e. h_{i+1} = 1.03·h_i from ring to ring.
  const double h1 = f.targetH(0.1 + 0.002 / 1.23, 0.0, 0.0, none);
  EXPECT_NEAR(h1 / 0.002, 1.03, 1e-12);
  EXPECT_DOUBLE_EQ(f.targetH(5.0, 0.0, 0.0, none), 0.02);  // capped at the coarsest h
  // The disc travels: at t = 1 s its centre is at x = 2 m.
  EXPECT_DOUBLE_EQ(f.targetH(2.05, 0.0, 1.0, none), 0.002);
  EXPECT_GT(f.targetH(0.05, 0.0, 1.0, none), 0.002);

  WallSet walls;  // a band of 0.05 m about a square hull of half-side 0.1 m at (1, 0)
  const int k = walls.addHull({{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}},
                              {{1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}});
  RefinementZone band;
  band.kind = RefinementZone::Kind::HullBand;
  band.hull = k;
  band.h_m = 0.004;
  band.band_m = 0.05;
  const RefinementField fb({band}, 0.02, 1.03, 1.23);
  EXPECT_DOUBLE_EQ(fb.targetH(1.14, 0.0, 0.0, walls), 0.004);  // 0.04 m off the face
  EXPECT_NEAR(fb.targetH(1.25, 0.0, 0.0, walls), 0.004 + 0.03 * 1.23 * 0.1, 1e-12);
  walls.setHullMotion(k, {{3.0, 0.0, 0.0}, {0.0, 0.0, 0.0}});  // the band goes with the hull
  EXPECT_DOUBLE_EQ(fb.targetH(3.14, 0.0, 0.0, walls), 0.004);
}

TEST(ParticleRefinement, SplitKeepsMassMomentumAndSpinAndFillsTheParentsCell) {
  ParticleSet ps = block(10, 0.0, 0.0, kH, 1);
  const ParticleTotals before = particleTotals(ps);
  const std::size_t n = ps.fluidCount();
  // Target h/4: every particle splits twice, into 16.
  const std::vector<double> target(n, 0.25 * kH);
  const std::vector<char> no_merge(n, 0);
  const WallSet none;
  const RefinementStats st = refineParticles(ps, target, no_merge, none, RefinementParams{});
  ASSERT_EQ(ps.fluidCount(), 16 * n);
  EXPECT_EQ(st.splits, 5 * n);  // one split of the parent, four of its children
  EXPECT_EQ(st.merges, 0u);
  const ParticleTotals after = particleTotals(ps);
  const double scale = after.scale;
  EXPECT_NEAR(after.m, before.m, 1e-13 * before.m);  // round-off of the sum order only
  EXPECT_NEAR(after.px, before.px, 1e-13 * scale);
  EXPECT_NEAR(after.py, before.py, 1e-13 * scale);
  EXPECT_NEAR(after.lz, before.lz, 1e-12 * scale);  // the children's centre is the parent
  EXPECT_NEAR(after.volume, before.volume, 1e-13 * before.volume);
  // The children lie on the lattice of a quarter of the spacing: every pair of children is at
  // least that far apart, and the smallest h is a quarter.
  double d_min = 1e9;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    EXPECT_DOUBLE_EQ(ps.h[i], 0.25 * kH);
    for (std::size_t j = i + 1; j < ps.fluidCount(); ++j)
      d_min = std::min(d_min, std::hypot(ps.x[i] - ps.x[j], ps.y[i] - ps.y[j]));
  }
  EXPECT_NEAR(d_min, 0.25 * kDx, 1e-12);
  std::set<std::int64_t> ids(ps.id.begin(), ps.id.end());
  EXPECT_EQ(ids.size(), ps.fluidCount());
}

TEST(ParticleRefinement, ChildrenFollowTheParentsSlopesKeepingMomentumAndSpin) {
  // A linear density and velocity field (with a rotation part) on a lattice: the renormalised
  // gradient is exact for it, and the limiter leaves it alone in the interior.
  ParticleSet ps = block(14, 0.0, 0.0, kH, 1);
  const double grho[2] = {40.0, -90.0}, gvx[2] = {3.0, -5.0}, gvy[2] = {2.0, -1.0};
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    ps.rho[i] = 1000.0 + grho[0] * ps.x[i] + grho[1] * ps.y[i];
    ps.vx[i] = 0.5 + gvx[0] * ps.x[i] + gvx[1] * ps.y[i];
    ps.vy[i] = -0.2 + gvy[0] * ps.x[i] + gvy[1] * ps.y[i];
  }
  NeighbourList nl;
  nl.build(ps, 0.2 * kH);
  const std::size_t n = ps.fluidCount(), centre = 7 * 14 + 7;
  const FieldSlopes s = limitedSlopes(ps, nl, centre, 0.25 * std::sqrt(2.0) * kDx);
  for (int a = 0; a < 2; ++a) {  // round-off of sums of ~30 terms of size ρ/h
    EXPECT_NEAR(s.rho[a], grho[a], 1e-9 * 1000.0 / kH);
    EXPECT_NEAR(s.vx[a], gvx[a], 1e-9 / kH);
    EXPECT_NEAR(s.vy[a], gvy[a], 1e-9 / kH);
  }
  // At an extremum there is nothing to reconstruct: the limiter zeroes the slope.
  ParticleSet peak = block(14, 0.0, 0.0, kH, 1);
  for (std::size_t i = 0; i < n; ++i)
    peak.rho[i] = 1000.0 - std::abs(peak.x[i] - peak.x[centre]);
  nl.build(peak, 0.2 * kH);
  EXPECT_EQ(limitedSlopes(peak, nl, centre, 0.25 * kDx).rho[0], 0.0);

  // The centre row splits along its slopes: each child has the linear field's density at its
  // place and the strain part of the velocity gradient; mass, momentum and spin are kept.
  nl.build(ps, 0.2 * kH);
  std::vector<double> target(n, kH);
  target[centre] = 0.5 * kH;
  std::vector<FieldSlopes> slopes(n);
  slopes[centre] = s;
  const ParticleTotals before = particleTotals(ps);
  const double x0 = ps.x[centre], y0 = ps.y[centre], rho0 = ps.rho[centre];
  const double vx0 = ps.vx[centre], vy0 = ps.vy[centre];
  refineParticles(ps, target, std::vector<char>(n, 0), WallSet{}, RefinementParams{}, slopes);
  ASSERT_EQ(ps.fluidCount(), n + 3);
  const double sxy = 0.5 * (gvx[1] + gvy[0]);
  int children = 0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const double dx = ps.x[i] - x0, dy = ps.y[i] - y0;
    if (std::hypot(dx, dy) > 0.5 * kDx) continue;
    ++children;
    EXPECT_NEAR(ps.rho[i], rho0 + grho[0] * dx + grho[1] * dy, 1e-9);
    EXPECT_NEAR(ps.vx[i], vx0 + gvx[0] * dx + sxy * dy, 1e-9);
    EXPECT_NEAR(ps.vy[i], vy0 + sxy * dx + gvy[1] * dy, 1e-9);
  }
  EXPECT_EQ(children, 4);
  const ParticleTotals after = particleTotals(ps);
  EXPECT_NEAR(after.m, before.m, 1e-13 * before.m);
  EXPECT_NEAR(after.px, before.px, 1e-13 * after.scale);
  EXPECT_NEAR(after.py, before.py, 1e-13 * after.scale);
  EXPECT_NEAR(after.lz, before.lz, 1e-12 * after.scale);  // Σ δ × S·δ = 0 for symmetric S
}

TEST(ParticleRefinement, HalfDiscLatticeSplitsIntoTheLatticeOfHalfItsSpacing) {
  // The half-disc lattice: inside the wall by Δx/2, symmetric about x = 0, masses tiling the
  // half disc; one split of every particle gives nodes of the lattice of h/2 (a subset: the
  // finer lattice also has nodes in the strip along the wall that the coarse one leaves).
  const TaitEos eos({1000.0, 20.0, 7.0, 0.0});
  const double radius = 0.5, h = 0.04, dx = h / 1.23;
  LayoutParams lp;
  lp.h = h;
  lp.gravity = 0.0;
  ParticleSet coarse, fine;
  fillHalfDiscLattice(coarse, eos, lp, radius);
  lp.h = 0.5 * h;
  fillHalfDiscLattice(fine, eos, lp, radius);
  double mass = 0.0, x_sum = 0.0;
  for (std::size_t i = 0; i < coarse.fluidCount(); ++i) {
    EXPECT_LE(std::hypot(coarse.x[i], coarse.y[i]), radius - 0.5 * dx + 1e-12);
    EXPECT_LT(coarse.y[i], 0.0);
    mass += coarse.m[i];
    x_sum += coarse.x[i];
  }
  EXPECT_NEAR(x_sum, 0.0, 1e-12);  // symmetric about x = 0
  // The lattice leaves a strip of about Δx/2 to a spacing along the curved wall unfilled.
  const double area = 0.5 * std::numbers::pi * radius * radius;
  EXPECT_GT(mass, 1000.0 * area * (1.0 - 1.5 * dx * std::numbers::pi * radius / area));
  EXPECT_LT(mass, 1000.0 * area);
  const std::size_t n = coarse.fluidCount();
  refineParticles(coarse, std::vector<double>(n, 0.5 * h), std::vector<char>(n, 0), WallSet{},
                  RefinementParams{});
  ASSERT_EQ(coarse.fluidCount(), 4 * n);
  std::set<std::pair<long, long>> nodes;  // the fine lattice's nodes, in units of 1e-9 m
  for (std::size_t i = 0; i < fine.fluidCount(); ++i)
    nodes.insert({std::lround(fine.x[i] * 1e9), std::lround(fine.y[i] * 1e9)});
  for (std::size_t i = 0; i < coarse.fluidCount(); ++i) {
    // A child nearer the wall than its own Δx/2 is not on the finer lattice: with the basin's
    // wall in the WallSet the pass does not make it (the wall clearance).
    if (std::hypot(coarse.x[i], coarse.y[i]) > radius - 0.25 * dx) continue;
    EXPECT_TRUE(nodes.count({std::lround(coarse.x[i] * 1e9), std::lround(coarse.y[i] * 1e9)}))
        << "child " << i << " at (" << coarse.x[i] << ", " << coarse.y[i] << ") off the lattice";
    EXPECT_DOUBLE_EQ(coarse.m[i], fine.m[0]);
  }
}

TEST(ParticleRefinement, MergeKeepsMassMomentumAndVolume) {
  ParticleSet ps = block(12, 0.0, 0.0, kH, 2);
  const ParticleTotals before = particleTotals(ps);
  const std::size_t n = ps.fluidCount();
  const std::vector<double> target(n, 4.0 * kH);  // every particle is far too fine
  const std::vector<char> may(n, 1);
  const RefinementStats st = refineParticles(ps, target, may, WallSet{}, RefinementParams{});
  // On a square lattice every particle finds a partner: half as many rows.
  EXPECT_EQ(st.merges, n / 2);
  EXPECT_EQ(ps.fluidCount(), n / 2);
  const ParticleTotals after = particleTotals(ps);
  const double scale = after.scale;
  EXPECT_NEAR(after.m, before.m, 1e-13 * before.m);
  EXPECT_NEAR(after.px, before.px, 1e-13 * scale);
  EXPECT_NEAR(after.py, before.py, 1e-13 * scale);
  EXPECT_NEAR(after.volume, before.volume, 1e-13 * before.volume);
  // Twice the area per particle: a natural h of √2·h, stretched towards the coarser target
  // as far as the bound allows.
  const RefinementParams prm;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i)
    EXPECT_NEAR(ps.h[i], prm.stretch * std::sqrt(2.0) * kH, 1e-15);
  std::set<std::int64_t> ids(ps.id.begin(), ps.id.end());
  EXPECT_EQ(ids.size(), ps.fluidCount());
  // Rows flagged as not mergeable (a free surface) stay as they are.
  ParticleSet kept = block(6, 0.0, 0.0, kH, 3);
  const std::vector<char> none(kept.fluidCount(), 0);
  const std::vector<double> t2(kept.fluidCount(), 4.0 * kH);
  EXPECT_EQ(refineParticles(kept, t2, none, WallSet{}, RefinementParams{}).merges, 0u);
  EXPECT_EQ(kept.fluidCount(), 36u);
}

TEST(ParticleRefinement, PutsNothingInsideAHullOrBehindAWall) {
  // Coarse particles around a square hull (rotated) and next to a tank floor and wall, split
  // towards h/8: the rows along the walls split too, their children moved clear.
  WallSet walls = WallSet::rectangularTank(1.0, 1.0);
  const int k = walls.addHull({{-0.05, -0.05}, {0.05, -0.05}, {0.05, 0.05}, {-0.05, 0.05}},
                              {{0.5, 0.3, 0.3}, {0.0, 0.0, 0.0}});
  ParticleSet ps;
  std::int64_t id = 0;
  for (int a = 0; a < 60; ++a) {
    for (int b = 0; b < 30; ++b) {
      const double x = (a + 0.5) * kDx, y = (b + 0.5) * kDx;
      if (walls.hullDistance(k, x, y) > 0.5 * kDx)
        ps.addFluid(x, y, 0, 0, 1000, kH, 1000 * kDx * kDx, id++);
    }
  }
  const std::size_t n0 = ps.fluidCount();
  const std::vector<double> target(n0, kH / 8.0);
  const std::vector<char> no(n0, 0);
  const RefinementParams prm;
  const RefinementStats st = refineParticles(ps, target, no, walls, prm);
  EXPECT_EQ(st.splits, 21 * n0);
  std::size_t left_coarse = 0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const double dx = ps.h[i] / prm.h_over_dx;
    EXPECT_GT(walls.hullDistance(k, ps.x[i], ps.y[i]), 0.0) << "a particle inside the hull";
    EXPECT_GT(ps.y[i], 0.0) << "a particle below the floor";
    EXPECT_GT(ps.x[i], 0.0) << "a particle behind the left wall";
    // Each row is at least wall_clearance of its own Δx clear of every wall (less round-off):
    // a child that would not be is moved out to it, so the rows along the walls split too.
    if (ps.h[i] > 0.5 * kH) ++left_coarse;
    EXPECT_FALSE(walls.mayCross(ps.x[i], ps.y[i], (1.0 - 1e-9) * prm.wall_clearance * dx))
        << "a child too near a wall at (" << ps.x[i] << ", " << ps.y[i] << ")";
  }
  EXPECT_EQ(left_coarse, 0u);
  EXPECT_EQ(ps.fluidCount(), 64 * n0);  // every particle split three times, into 64
}

TEST(ParticleRefinement, SmoothingLengthFollowsTheTargetWithinItsBounds) {
  ParticleSet ps = block(4, 0.0, 0.0, kH, 4);
  const std::size_t n = ps.fluidCount();
  const RefinementParams prm;
  std::vector<double> target(n);
  for (std::size_t i = 0; i < n; ++i)
    target[i] = kH * (1.0 + 0.03 * static_cast<double>(i));  // 1 to 1.45 h: neither split nor merge
  const std::vector<char> no(n, 0);
  const RefinementStats st = refineParticles(ps, target, no, WallSet{}, prm);
  EXPECT_EQ(st.splits + st.merges, 0u);
  EXPECT_EQ(ps.fluidCount(), n);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_DOUBLE_EQ(ps.h[i], std::min(target[i], prm.stretch * kH)) << i;
  EXPECT_GT(st.resized, 0u);
}

TEST(ParticleRefinement, ChildTakesTheTargetAtItsOwnPlace) {
  // One particle of 4·h split towards a zone edge at y = 0 (target h below it, 1.2·h above):
  // at the parent's place (y = 0) the target is h, so it splits down to h; a child then takes
  // the target where it lies, not its parent's. Without `child_target` a child keeps its
  // parent's target (h), so all sixteen take h. Tolerance: the round-off of h_n = 1.23·√(m/ρ0).
  const double h = kH;
  auto edge = [h](double /*x*/, double y) { return y < 0.0 ? h : 1.2 * h; };
  ParticleSet ps;
  const double dx4 = 4.0 * h / 1.23;
  ps.addFluid(0.0, 0.0, 0.0, 0.0, 1000.0, 4.0 * h, 1000.0 * dx4 * dx4, 0);
  ParticleSet copy = ps;
  const std::vector<double> target{h};
  const std::vector<char> no{0};
  const RefinementParams prm;
  refineParticles(ps, target, no, WallSet{}, prm, {}, edge);
  refineParticles(copy, target, no, WallSet{}, prm);
  ASSERT_EQ(ps.fluidCount(), 16u);
  ASSERT_EQ(copy.fluidCount(), 16u);
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const double expected = ps.y[i] < 0.0 ? h : prm.stretch * h;  // clamped to [h, 1.1·h]
    EXPECT_NEAR(ps.h[i], expected, 1e-15) << i;
    EXPECT_NEAR(copy.h[i], h, 1e-15) << i;
  }
}

TEST(ParticleRefinement, MergedParticleDoesNotLandOnAnother) {
  // Two candidates 1.2 Δx apart with a third particle (a free-surface one, not a candidate)
  // half-way between them: their merged centre would sit on it, so they stay as they are.
  ParticleSet ps;
  const double m = 1000.0 * kDx * kDx;
  ps.addFluid(0.0, 0.0, 0, 0, 1000, kH, m, 0);
  ps.addFluid(1.2 * kDx, 0.0, 0, 0, 1000, kH, m, 1);
  ps.addFluid(0.6 * kDx, 0.0, 0, 0, 1000, kH, m, 2);
  const std::vector<double> target(3, 4.0 * kH);
  const std::vector<char> may{1, 1, 0};
  EXPECT_EQ(refineParticles(ps, target, may, WallSet{}, RefinementParams{}).merges, 0u);
  EXPECT_EQ(ps.fluidCount(), 3u);
  // Without the third particle they merge.
  ParticleSet two;
  two.addFluid(0.0, 0.0, 0, 0, 1000, kH, m, 0);
  two.addFluid(1.2 * kDx, 0.0, 0, 0, 1000, kH, m, 1);
  const std::vector<char> both{1, 1};
  EXPECT_EQ(refineParticles(two, {target.data(), 2}, both, WallSet{}, RefinementParams{}).merges,
            1u);
}

TEST(WallSet, MoveClearPutsAPointAtTheClearanceOfWallsAndHulls) {
  WallSet tank = WallSet::rectangularTank(1.0, 1.0);
  const double margin = 0.02;
  double x = 0.3, y = -0.01;  // behind the floor
  EXPECT_TRUE(tank.moveClear(x, y, margin));
  EXPECT_DOUBLE_EQ(x, 0.3);
  EXPECT_NEAR(y, margin, 1e-15);
  x = -0.005, y = 0.005;  // behind the corner of the floor and the left wall
  EXPECT_TRUE(tank.moveClear(x, y, margin));
  EXPECT_NEAR(x, margin, 1e-15);
  EXPECT_NEAR(y, margin, 1e-15);
  // Inside a square hull, nearest its top face: out through that face, `margin` above it.
  const int k = tank.addHull({{-0.05, -0.05}, {0.05, -0.05}, {0.05, 0.05}, {-0.05, 0.05}},
                             {{0.5, 0.5, 0.0}, {0.0, 0.0, 0.0}});
  x = 0.5, y = 0.54;
  EXPECT_TRUE(tank.moveClear(x, y, margin));
  EXPECT_NEAR(tank.hullDistance(k, x, y), margin, 1e-12);
  EXPECT_NEAR(x, 0.5, 1e-15);
  // Near the circular wall of a basin: moved radially to `margin` inside it.
  const WallSet basin = WallSet::halfDiscBasin(1.0);
  x = 0.0, y = -0.995;
  EXPECT_TRUE(basin.moveClear(x, y, margin));
  EXPECT_NEAR(std::hypot(x, y), 1.0 - margin, 1e-12);
  // Already clear: not moved.
  x = 0.1, y = -0.5;
  EXPECT_TRUE(basin.moveClear(x, y, margin));
  EXPECT_EQ(x, 0.1);
  EXPECT_EQ(y, -0.5);
}

TEST(ParticleRefinement, RowsOnceSplitCountsWhatRepeatedPassesLeave) {
  // Brute force: passes with the target re-read at every row's place, repeated until none
  // splits, against the count of the recursion; a graded target (h/8 at the centre, rising at
  // the slope of the graded layout) makes rows split by 0 to 3 levels.
  ParticleSet ps = block(12, 0.0, 0.0, kH, 3);
  const double c = 6.0 * kDx;
  const auto target = [c](double x, double y) {
    return std::min(kH, kH / 8.0 + 0.037 * std::max(0.0, std::hypot(x - c, y - c) - 0.02));
  };
  const RefinementParams prm;
  const double predicted = rowsOnceSplit(ps, target, prm);
  for (int pass = 0; pass < 10; ++pass) {
    const std::size_t n = ps.fluidCount();
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i)
      t[i] = target(ps.x[i], ps.y[i]);
    if (refineParticles(ps, t, std::vector<char>(n, 0), WallSet{}, prm).splits == 0) break;
  }
  EXPECT_EQ(predicted, static_cast<double>(ps.fluidCount()));  // the same rule, exactly
  EXPECT_GT(predicted, 4.0 * 144.0);                           // and the target did split most rows
  // Where the target is the rows' own h or coarser, each row counts as one.
  EXPECT_EQ(rowsOnceSplit(
                block(5, 0.0, 0.0, kH, 4), [](double, double) { return kH; }, prm),
            25.0);
}
