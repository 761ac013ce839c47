/// Ghosts on a moving hull: free-slip mirroring (28)-(31) with the wall velocity
/// V_M = V_G + ω × (M − G); convex and concave corners; kernel completeness.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "bodies/HullShapes.hpp"
#include "fluid/FluidSolver.hpp"
#include "fluid/GhostBuilder.hpp"
#include "fluid/LatticeLayout.hpp"

using namespace slamsph;
using fluid::HullMotion;

namespace {
fluid::FluidParams still(double h) {
  fluid::FluidParams prm;
  prm.eos = {1000.0, 20.0, 7.0, 0.0};
  prm.skin = 0.3 * h;
  return prm;
}

// A lattice filling [-L, L]² with a hull at the origin, inside particles removed.
fluid::FluidSolver immersed(const std::vector<bodies::Vec2>& hull, const HullMotion& m, double h,
                            double L) {
  fluid::ParticleSet ps;
  fluid::TaitEos eos(still(h).eos);
  fluid::fillRectangle(ps, eos, {h, 1.23, 0.0, 0.0}, -L, L, -L, L);
  fluid::WallSet walls;
  walls.addHull(hull, m);
  fluid::FluidSolver solver(still(h), ps, walls);
  solver.removeInsideHulls();
  return solver;
}

std::vector<bodies::Vec2> square(double a) {
  return {{-a, -a}, {a, -a}, {a, a}, {-a, a}};
}
}  // namespace

TEST(HullGhosts, ShepardCompleteAlongEdgesOfABox) {
  // Hull faces half a lattice spacing from the nearest lattice line (spacing as fillRectangle).
  const double h = 0.01, L = 0.3, sp = 2 * L / std::round(2 * L / (h / 1.23));
  const double a = L - std::round((L - 0.1) / sp) * sp;
  auto solver = immersed(square(a), {}, h, L);
  const auto s = solver.shepardSums();
  const auto& p = solver.particles();
  int checked = 0;
  for (std::size_t i = 0; i < p.fluidCount(); ++i) {
    // Distance to the box, corners (the convex cone) included.
    const double dx = std::abs(p.x[i]) - a, dy = std::abs(p.y[i]) - a;
    const double dist = std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
    if (dist < 2 * h) {
      EXPECT_NEAR(s[i], 1.0, 0.02) << p.x[i] << ", " << p.y[i];  // the ghost completeness bound
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(HullGhosts, ConvexCornersOfTheZhaoWedge) {
  const double h = 0.004;
  auto params = bodies::zhaoWedgeParams();
  const auto wedge = bodies::makeWedge(params);
  // Heeled by 0.3 rad and off the lattice lines; a Cartesian lattice cut by inclined faces puts
  // particles arbitrarily close to them, so kernel completeness is checked on the box above.
  auto solver = immersed(wedge.vertices(), {{0.00123, 0.00071, 0.3}, 0, 0, 0}, h, 0.45);
  solver.shepardSums();
  // Each fluid particle has at most one ghost of a convex hull that counts (mass > 0):
  // nothing counted twice. Candidates that do not belong carry no mass.
  const auto& p = solver.particles();
  std::map<std::uint32_t, int> per_source;
  const auto& refs = solver.ghosts().ghosts();
  for (std::size_t g = 0; g < refs.size(); ++g)
    per_source[refs[g].source] += p.m[p.fluidCount() + g] > 0.0;
  for (const auto& [src, n] : per_source)
    EXPECT_LE(n, 1) << "source " << src;
  EXPECT_GT(solver.ghosts().activeCount(p), 100u);
  // Every ghost that counts lies inside the hull, none in the fluid.
  for (std::size_t g = p.fluidCount(); g < p.size(); ++g) {
    if (p.m[g] > 0.0) {
      EXPECT_TRUE(solver.walls().insideHull(0, p.x[g], p.y[g]));
    }
  }
}

TEST(HullGhosts, ConcaveCornerGetsTheDoubleImage) {
  const double h = 0.01;
  // An L-shaped hull: its inner corner at (0, 0) is concave seen from the fluid.
  const std::vector<bodies::Vec2> ell{{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.0},
                                      {0.0, 0.0},   {0.0, 0.2},  {-0.2, 0.2}};
  auto solver = immersed(ell, {}, h, 0.4);
  solver.shepardSums();
  const auto& p = solver.particles();
  int doubles = 0;
  const auto& refs = solver.ghosts().ghosts();
  for (std::size_t g = 0; g < refs.size(); ++g)
    doubles += refs[g].second >= 0 && p.m[p.fluidCount() + g] > 0.0;
  EXPECT_GT(doubles, 0);
  for (std::size_t g = p.fluidCount(); g < p.size(); ++g) {
    if (p.m[g] > 0.0) {
      EXPECT_TRUE(solver.walls().insideHull(0, p.x[g], p.y[g])) << p.x[g] << ", " << p.y[g];
    }
  }
}

TEST(HullGhosts, GhostVelocityFollowsTheRigidWallMotion) {
  // One particle at rest beside the bottom face of a box moving up at V and spinning at ω:
  // ghost normal velocity = 2 V_M·n − v·n, tangential = v·t, with V_M = V_G + ω × (M − G).
  const double a = 0.1, V = 2.0, w = 3.0;
  fluid::WallSet walls;
  walls.addHull(square(a), {{0.0, 0.0, 0.0}, 0.0, V, w});
  fluid::ParticleSet ps;
  ps.addFluid(0.03, -a - 0.004, 0.5, -0.25, 1000, 0.01, 0.1, 0);
  fluid::FluidSolver solver(still(0.01), ps, walls);
  solver.shepardSums();  // builds ghosts
  const auto& p = solver.particles();
  ASSERT_EQ(p.ghostCount(), 1u);
  const std::size_t g = 1;
  EXPECT_NEAR(p.x[g], 0.03, 1e-15);
  EXPECT_NEAR(p.y[g], -a + 0.004, 1e-15);
  // M = (0.03, −a); V_M = (0 − ω·(−a), V + ω·0.03); normal n = (0, −1).
  const double vmx = w * a, vmy = V + w * 0.03;
  (void)vmx;
  EXPECT_NEAR(p.vx[g], 0.5, 1e-14);                  // tangential copied
  EXPECT_NEAR(p.vy[g], 2.0 * vmy - (-0.25), 1e-14);  // normal: 2V_M·n − v·n (signs folded)
}

namespace {
// The hull images that count and lie within kernel reach (|source − image| < 4h) of their
// source: (source, first, second) → image position and mass.
std::map<std::tuple<std::uint32_t, int, int>, std::tuple<double, double, double>> countingImages(
    const fluid::ParticleSet& p, const fluid::GhostBuilder& gb) {
  std::map<std::tuple<std::uint32_t, int, int>, std::tuple<double, double, double>> out;
  const auto& refs = gb.ghosts();
  for (std::size_t g = 0; g < refs.size(); ++g) {
    const std::size_t row = p.fluidCount() + g, s = refs[g].source;
    if (p.m[row] <= 0.0 || std::hypot(p.x[row] - p.x[s], p.y[row] - p.y[s]) >= 4.0 * p.h[s])
      continue;
    out[{refs[g].source, refs[g].first, refs[g].second}] = {p.x[row], p.y[row], p.m[row]};
  }
  return out;
}
}  // namespace

TEST(HullGhosts, ImagesThatCountFollowTheBodyBetweenListBuilds) {
  // Ghosts chosen at a list build, then the hull moves (by less than the skin relative to the
  // fluid) and only the stage refresh runs: the images that count must be exactly those a
  // fresh selection at the new pose gives (brute force), whatever the time since the build.
  const double h = 0.004, skin = 0.5 * h;
  const auto wedge = bodies::makeWedge(bodies::zhaoWedgeParams());
  const HullMotion before{{0.00123, 0.00071, 0.3}, 0, 0, 0};
  auto solver = immersed(wedge.vertices(), before, h, 0.45);
  fluid::ParticleSet stale = solver.particles();
  fluid::WallSet walls = solver.walls();
  const std::vector<double> skins(stale.fluidCount(), skin);
  fluid::GhostBuilder kept;
  kept.select(stale, walls, skins, {});
  const auto at_build = countingImages(stale, kept);
  // Translation 0.2 s per axis and a rotation moving the hull's farthest point by 0.2 s.
  const double dtheta = 0.2 * skin / walls.hullRadius(0);
  const HullMotion after{{0.00123 + 0.2 * skin, 0.00071 - 0.2 * skin, 0.3 + dtheta}, 0, 0, 0};
  walls.setHullMotion(0, after);
  kept.refresh(stale, walls, {});
  fluid::ParticleSet fresh = solver.particles();
  fluid::GhostBuilder chosen;
  chosen.select(fresh, walls, skins, {});
  const auto followed = countingImages(stale, kept);
  const auto expected = countingImages(fresh, chosen);
  EXPECT_GT(expected.size(), 100u);
  EXPECT_EQ(followed, expected);  // same images, bit-identical positions and masses
  // The motion does change which images count (near the keel and the knuckles), so the test
  // would catch a ghost set frozen at the build.
  std::size_t changed = 0;
  for (const auto& [key, pos] : expected)
    changed += at_build.count(key) == 0;
  for (const auto& [key, pos] : at_build)
    changed += expected.count(key) == 0;
  EXPECT_GT(changed, 0u);
}
