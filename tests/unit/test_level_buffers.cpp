/// Level buffers (LevelBuffers.hpp): across a front of a factor 2 in spacing, each level sees a
/// complete lattice of its own, so a uniform pressure pushes nothing; the pair form across the
/// front does push.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fluid/FluidSolver.hpp"
#include "fluid/LevelBuffers.hpp"

using namespace slamsph::fluid;

namespace {

constexpr double kDx = 0.01;  // fine spacing [m]
constexpr double kRho0 = 1000.0;
constexpr double kWidth = 0.4;  // each half of the block [m]

/// Fine lattice (Δx) on x < 0 and coarse lattice (2Δx) on x > 0, both in cells
/// [j·Δx_k, (j+1)·Δx_k) as the refinement's nested lattices are, at a uniform density above ρ0.
ParticleSet twoLattices() {
  ParticleSet ps;
  const double rho = kRho0 * 1.01;
  std::int64_t id = 0;
  for (int level = 0; level < 2; ++level) {
    const double dx = kDx * (level + 1), x0 = level == 0 ? -kWidth : 0.0;
    const int nx = static_cast<int>(std::lround(kWidth / dx));
    const int ny = static_cast<int>(std::lround(2.0 * kWidth / dx));
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) {
        ps.addFluid(x0 + (i + 0.5) * dx, (j + 0.5) * dx, 0.0, 0.0, rho, 1.23 * dx, kRho0 * dx * dx,
                    id++);
      }
    }
  }
  return ps;
}

FluidParams params(bool buffers) {
  FluidParams prm;
  prm.eos = {kRho0, 20.0, 7.0, 0.0};
  prm.skin = 0.3 * kDx;
  prm.level_buffers = buffers;
  prm.level_buffer = {kRho0 * kDx * kDx, kDx};
  return prm;
}

/// The largest |a|·ρ·h/P over the rows 2.5 coarse supports or more inside the block's outer
/// edges (where the kernel is complete but for the front), and how many rows that is.
std::pair<double, int> worstFrontPush(bool buffers) {
  FluidSolver solver(params(buffers), twoLattices(), WallSet{});
  solver.beginStep();
  solver.evaluateRates(0.0);
  const ParticleSet& ps = solver.particles();
  const double margin = 2.5 * 2.0 * 1.23 * 2.0 * kDx;
  double worst = 0.0;
  int rows = 0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const bool inside = ps.x[i] > -kWidth + margin && ps.x[i] < kWidth - margin &&
                        ps.y[i] > margin && ps.y[i] < 2.0 * kWidth - margin;
    if (!inside) continue;
    ++rows;
    const double a = std::hypot(solver.ax()[i], solver.ay()[i]);
    worst = std::max(worst, a * ps.rho[i] * ps.h[i] / ps.p[i]);
  }
  return {worst, rows};
}

}  // namespace

TEST(LevelBuffers, UniformPressureAcrossAFrontPushesNothing) {
  const auto [direct, n_direct] = worstFrontPush(false);
  const auto [buffered, n_buffered] = worstFrontPush(true);
  std::printf("worst push in P/(rho h) over %d rows: direct %.4f, buffers %.3g\n", n_direct, direct,
              buffered);
  ASSERT_GT(n_direct, 500);  // the front's rows are among them
  EXPECT_EQ(n_direct, n_buffered);
  // The pair form across a factor-2 front: about 0.3·P/(ρh) at the first fine row.
  EXPECT_GT(direct, 0.1);
  // Within levels the sums are those of two complete lattices: zero but for round-off of the
  // ~30 terms of size P/(ρh), 1e-12 relative.
  EXPECT_LT(buffered, 1e-10);
}

TEST(LevelBuffers, ParentsKeepTheirMembersMassAndCentre) {
  ParticleSet ps = twoLattices();
  FluidSolver solver(params(true), ps, WallSet{});
  solver.beginStep();
  const ParticleSet& out = solver.particles();
  const std::size_t n = out.fluidCount();
  ASSERT_GT(out.size(), n);  // buffer rows exist
  double child_mass = 0.0, parent_mass = 0.0;
  int parents = 0;
  for (std::size_t r = n; r < out.size(); ++r) {
    if (out.m[r] < 2.0 * kRho0 * kDx * kDx) {
      child_mass += out.m[r];
      // A child sits on the fine lattice in the coarse half.
      EXPECT_GT(out.x[r], 0.0);
      EXPECT_NEAR(std::fmod(out.x[r] / kDx, 1.0), 0.5, 1e-9);
    } else {
      parent_mass += out.m[r];
      ++parents;
      // A parent of four fine rows sits on the coarse lattice in the fine half.
      EXPECT_LT(out.x[r], 0.0);
      EXPECT_NEAR(out.m[r], 4.0 * kRho0 * kDx * kDx, 1e-12);
      EXPECT_NEAR(std::fmod(-out.x[r] / (2.0 * kDx), 1.0), 0.5, 1e-9);
      EXPECT_NEAR(std::fmod(out.y[r] / (2.0 * kDx), 1.0), 0.5, 1e-9);
    }
  }
  EXPECT_GT(parents, 10);
  EXPECT_GT(child_mass, 0.0);
  // Each child carries a quarter of its source, so the children total whole coarse rows.
  const double coarse_mass = 4.0 * kRho0 * kDx * kDx;
  EXPECT_NEAR(std::fmod(child_mass / coarse_mass + 0.5, 1.0), 0.5, 1e-9);
  EXPECT_NEAR(std::fmod(parent_mass / coarse_mass + 0.5, 1.0), 0.5, 1e-9);
}

TEST(LevelBuffers, RatesAreBitIdenticalOnOneAndTwoThreads) {
  auto rates = [](int threads) {
    omp_set_num_threads(threads);
    ParticleSet ps = twoLattices();
    for (std::size_t i = 0; i < ps.fluidCount(); ++i) {  // a flow, so that every term is busy
      ps.vx[i] = 0.3 * std::sin(7.0 * ps.y[i]);
      ps.vy[i] = 0.2 * std::cos(5.0 * ps.x[i]);
    }
    FluidParams prm = params(true);
    prm.alpha = 0.1;
    FluidSolver solver(prm, ps, WallSet{});
    solver.beginStep();
    solver.evaluateRates(0.0);
    return std::vector<double>(solver.ay().begin(), solver.ay().end());
  };
  const std::vector<double> one = rates(1), two = rates(2);
  omp_set_num_threads(2);
  EXPECT_EQ(one, two);
}

TEST(LevelBuffers, MassClassesStepByTwoPerLevelAndOnePerMerge) {
  const double m = 1.0;
  EXPECT_EQ(LevelBuffers::massClass(m, m), 0);
  EXPECT_EQ(LevelBuffers::massClass(2.0 * m, m), 1);  // a merged pair
  EXPECT_EQ(LevelBuffers::massClass(4.0 * m, m), 2);  // a level up
  EXPECT_EQ(LevelBuffers::massClass(16.0 * m * (1.0 - 1e-14), m), 4);
  EXPECT_EQ(LevelBuffers::massClass(0.25 * m, m), -2);
}

TEST(LevelBuffers, ListPairsFluidRowsOneClassApartAndBufferRowsWithinTheirClass) {
  ParticleSet ps;
  const double h = 0.01;
  ps.addFluid(0.0, 0.0, 0, 0, 1000.0, h, 1.0, 0);      // class 0
  ps.addFluid(0.5 * h, 0.0, 0, 0, 1000.0, h, 2.0, 1);  // class 1: a merged pair
  ps.addFluid(0.0, 0.5 * h, 0, 0, 1000.0, h, 4.0, 2);  // class 2: a level up
  ps.resizeGhosts(1);                                  // one buffer row, class 1
  ps.x[3] = 0.5 * h;
  ps.y[3] = 0.5 * h;
  ps.h[3] = h;
  const std::vector<int> classes{0, 1, 2, 1};
  NeighbourList nl;
  nl.build(ps, std::vector<double>(4, 0.0), &classes, 3);
  auto of = [&nl](std::size_t i) {
    std::vector<std::uint32_t> v(nl.neighbours().begin() + nl.offsets()[i],
                                 nl.neighbours().begin() + nl.offsets()[i + 1]);
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(of(0), (std::vector<std::uint32_t>{1}));        // not a level apart, not the buffer
  EXPECT_EQ(of(1), (std::vector<std::uint32_t>{0, 2, 3}));  // both levels, and its class's buffer
  EXPECT_EQ(of(2), (std::vector<std::uint32_t>{1}));
  // Without classes, every pair.
  nl.build(ps, std::vector<double>(4, 0.0));
  EXPECT_EQ(of(0), (std::vector<std::uint32_t>{1, 2, 3}));
}
