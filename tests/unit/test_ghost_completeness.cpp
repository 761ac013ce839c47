/// Ghost completeness: the Shepard sum over fluid and ghosts is 1 ± 0.02 at
/// every particle within 2h of a wall, corners included.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/FluidSolver.hpp"
#include "fluid/LatticeLayout.hpp"

using namespace slamsph::fluid;

namespace {
FluidParams stillWater() {
  FluidParams prm;
  prm.eos = {1000.0, 20.0, 7.0, 0.0};
  prm.gravity = 0.0;  // uniform density: the Shepard sum then measures kernel completeness only
  return prm;
}
}  // namespace

TEST(GhostCompleteness, RectangularTankIncludingCorners) {
  const double width = 1.0, height = 0.5, h = 0.02;
  FluidParams prm = stillWater();
  prm.skin = 0.3 * h;
  ParticleSet ps;
  TaitEos eos(prm.eos);
  fillRectangle(ps, eos, {h, 1.23, 0.0, height}, 0.0, width, 0.0, height);
  FluidSolver solver(prm, ps, WallSet::rectangularTank(width, height + 0.5));
  const auto s = solver.shepardSums();
  const ParticleSet& p = solver.particles();
  int checked = 0, corners = 0;
  for (std::size_t i = 0; i < p.fluidCount(); ++i) {
    const double d_wall = std::min({p.x[i], width - p.x[i], p.y[i]});
    const bool below_surface = height - p.y[i] > 2.0 * h;  // the top is a free surface
    if (d_wall < 2.0 * h && below_surface) {
      EXPECT_NEAR(s[i], 1.0, 0.02)
          << "x = " << p.x[i] << " y = " << p.y[i];  // 2 %: the completeness asked near walls
      ++checked;
      if (p.y[i] < 2.0 * h && (p.x[i] < 2.0 * h || width - p.x[i] < 2.0 * h)) ++corners;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_EQ(corners, 8);  // 2 × 2 lattice particles within 2h of both walls at each corner
  // Exactly one doubly mirrored image per particle within reach (2h + skin) of both walls of a
  // corner: none missing, none counted twice.
  int doubles = 0, expected = 0;
  for (const GhostRef& g : solver.ghosts().ghosts())
    doubles += g.second >= 0;
  const double reach = 2.0 * h + prm.skin;
  for (std::size_t i = 0; i < p.fluidCount(); ++i) {
    expected += p.y[i] < reach && (p.x[i] < reach || width - p.x[i] < reach);
  }
  EXPECT_EQ(doubles, expected);
}

TEST(GhostCompleteness, HalfDiscBasin) {
  const double radius = 0.5, h = 0.012;
  FluidParams prm = stillWater();
  prm.skin = 0.3 * h;
  ParticleSet ps;
  TaitEos eos(prm.eos);
  fillHalfDiscPolar(ps, eos, {h, 1.23, 0.0, 0.0}, radius);
  FluidSolver solver(prm, ps, WallSet::halfDiscBasin(radius));
  const auto s = solver.shepardSums();
  const ParticleSet& p = solver.particles();
  int checked = 0;
  for (std::size_t i = 0; i < p.fluidCount(); ++i) {
    const double d_wall = radius - std::hypot(p.x[i], p.y[i]);
    if (d_wall < 2.0 * h && -p.y[i] > 2.0 * h) {
      EXPECT_NEAR(s[i], 1.0, 0.02)
          << "x = " << p.x[i] << " y = " << p.y[i];  // 2 %: the completeness asked near walls
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(GhostCompleteness, NoGhostLandsInTheFluid) {
  const double width = 0.6, height = 0.3, h = 0.02;
  FluidParams prm = stillWater();
  prm.skin = 0.3 * h;
  ParticleSet ps;
  TaitEos eos(prm.eos);
  fillRectangle(ps, eos, {h, 1.23, 0.0, height}, 0.0, width, 0.0, height);
  FluidSolver solver(prm, ps, WallSet::rectangularTank(width, height));
  solver.shepardSums();
  const ParticleSet& p = solver.particles();
  for (std::size_t g = p.fluidCount(); g < p.size(); ++g) {
    const bool inside = p.x[g] > 0.0 && p.x[g] < width && p.y[g] > 0.0;
    EXPECT_FALSE(inside) << "ghost at " << p.x[g] << ", " << p.y[g];
  }
}
