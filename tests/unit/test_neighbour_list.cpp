/// The Verlet list equals a brute-force O(N²) search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "fluid/CellGrid.hpp"
#include "fluid/NeighbourList.hpp"

using namespace slamsph::fluid;

namespace {
ParticleSet randomCloud(std::size_t n, double h_min, double h_ratio, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 1.0), u(0.0, 1.0);
  ParticleSet ps;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = pos(rng), y = 0.5 * pos(rng);
    // h grows with x, as in a graded layout, plus noise; ratio max/min up to h_ratio.
    const double h = h_min * std::pow(h_ratio, 0.7 * x + 0.3 * u(rng));
    ps.addFluid(x, y, 0, 0, 1000, h, 1, static_cast<std::int64_t>(k));
  }
  return ps;
}

std::set<std::uint32_t> listed(const NeighbourList& nl, std::size_t i) {
  return {nl.neighbours().begin() + nl.offsets()[i], nl.neighbours().begin() + nl.offsets()[i + 1]};
}

// Every true pair (r < 2·max(h_i, h_j)) must be in the list; every listed pair must be within
// the skin-enlarged cut-off.
void expectMatchesBruteForce(const ParticleSet& ps, const NeighbourList& nl, double skin_at_build,
                             double slack) {
  const std::size_t n = ps.fluidCount();
  for (std::size_t i = 0; i < n; ++i) {
    const auto got = listed(nl, i);
    for (std::size_t j = 0; j < ps.size(); ++j) {
      if (j == i) continue;
      const double r = std::hypot(ps.x[i] - ps.x[j], ps.y[i] - ps.y[j]);
      const double cut = 2.0 * std::max(ps.h[i], ps.h[j]);
      if (r < cut) {
        EXPECT_TRUE(got.count(static_cast<std::uint32_t>(j))) << i << " misses " << j;
      }
      if (got.count(static_cast<std::uint32_t>(j))) {
        EXPECT_LT(r, cut + skin_at_build + slack);
      }
    }
  }
}
}  // namespace

TEST(NeighbourList, EqualsBruteForceForVariableH) {
  for (double ratio : {1.0, 2.0, 3.0}) {
    ParticleSet ps = randomCloud(1500, 0.01, ratio, 7);
    NeighbourList nl;
    const double skin = 0.003;
    nl.build(ps, skin);
    // Right after the build the list is exactly the pairs within the cut-off plus skin.
    for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
      std::set<std::uint32_t> brute;
      for (std::size_t j = 0; j < ps.size(); ++j) {
        const double r = std::hypot(ps.x[i] - ps.x[j], ps.y[i] - ps.y[j]);
        if (j != i && r < 2.0 * std::max(ps.h[i], ps.h[j]) + skin) brute.insert(j);
      }
      ASSERT_EQ(listed(nl, i), brute) << "ratio " << ratio << " particle " << i;
    }
    EXPECT_FALSE(nl.needsRebuild(ps));
  }
}

TEST(NeighbourList, StaysCompleteAfterMotionUpToHalfTheSkin) {
  ParticleSet ps = randomCloud(1500, 0.01, 3.0, 11);
  NeighbourList nl;
  const double skin = 0.004;
  nl.build(ps, skin);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const double a = angle(rng), d = 0.4999 * skin;  // just under half the skin
    ps.x[k] += d * std::cos(a);
    ps.y[k] += d * std::sin(a);
  }
  EXPECT_FALSE(nl.needsRebuild(ps));
  expectMatchesBruteForce(ps, nl, skin, skin);  // listed pairs may have moved by up to a skin
  ps.x[0] += skin;  // one particle beyond half the skin forces a rebuild
  EXPECT_TRUE(nl.needsRebuild(ps));
}

// The look-ahead of a step's start (FluidSolver::prepare): a row that has moved d < s/2 is due
// when d + dt_ahead·|v| > s/2, and not when the sum stays below s/2.
TEST(NeighbourList, LookAheadCountsTheComingDisplacement) {
  ParticleSet ps = randomCloud(200, 0.01, 1.0, 21);
  NeighbourList nl;
  const double skin = 0.004;
  nl.build(ps, skin);
  ps.x[7] += 0.3 * skin;  // moved 0.3 s
  ps.vx[7] = 2.0;         // [m/s]
  EXPECT_FALSE(nl.needsRebuild(ps));
  EXPECT_FALSE(nl.needsRebuild(ps, 0.19 * skin / 2.0));  // 0.3 s + 0.19 s < s/2
  EXPECT_TRUE(nl.needsRebuild(ps, 0.21 * skin / 2.0));   // 0.3 s + 0.21 s > s/2
  ps.vx[7] = -2.0;  // the bound counts the speed, not the direction
  EXPECT_TRUE(nl.needsRebuild(ps, 0.21 * skin / 2.0));
}

// The cell order of the particle sort is the order a CellGrid sorts its members into.
TEST(CellGrid, CellOrderEqualsTheGridsSortedOrder) {
  ParticleSet ps = randomCloud(3000, 0.01, 3.0, 23);
  std::vector<std::uint32_t> members(ps.size());
  for (std::size_t k = 0; k < members.size(); ++k)
    members[k] = static_cast<std::uint32_t>(k);
  for (double cell : {0.005, 0.021, 0.3}) {
    CellGrid grid;
    grid.build(ps.x, ps.y, ps.h, members, cell);
    const std::vector<std::size_t> order = CellGrid::cellOrder(ps.x, ps.y, ps.size(), cell);
    ASSERT_EQ(order.size(), grid.sorted().size());
    for (std::size_t k = 0; k < order.size(); ++k)
      ASSERT_EQ(order[k], grid.sorted()[k]) << "cell " << cell << ", position " << k;
  }
}

TEST(NeighbourList, IsSymmetric) {
  ParticleSet ps = randomCloud(800, 0.01, 3.0, 5);
  NeighbourList nl;
  nl.build(ps, 0.002);
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    for (std::uint32_t j : listed(nl, i))
      EXPECT_TRUE(listed(nl, j).count(i));
  }
}

// Velocity-scaled skin (one skin per row): right after the build the list is exactly the pairs
// with r < 2·max(h_i, h_j) + (s_i + s_j)/2, and it stays complete while every row k has moved
// by less than s_k/2, the fast rows much farther than the base skin.
TEST(NeighbourList, PerRowSkinsEqualBruteForceAndStayCompleteAfterMotion) {
  ParticleSet ps = randomCloud(1500, 0.01, 3.0, 13);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0), angle(0.0, 2.0 * M_PI);
  const double base = 0.002;
  std::vector<double> skins(ps.size());
  for (double& s : skins)  // one row in ten gets up to 4× the base skin, as jet tips do
    s = u(rng) < 0.1 ? base * (1.0 + 3.0 * u(rng)) : base;
  NeighbourList nl;
  nl.build(ps, skins);
  EXPECT_DOUBLE_EQ(nl.skin(), *std::max_element(skins.begin(), skins.end()));
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    std::set<std::uint32_t> brute;
    for (std::size_t j = 0; j < ps.size(); ++j) {
      const double r = std::hypot(ps.x[i] - ps.x[j], ps.y[i] - ps.y[j]);
      const double cut = 2.0 * std::max(ps.h[i], ps.h[j]) + 0.5 * (skins[i] + skins[j]);
      if (j != i && r < cut) brute.insert(static_cast<std::uint32_t>(j));
    }
    ASSERT_EQ(listed(nl, i), brute) << "particle " << i;
  }
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const double a = angle(rng), d = 0.4999 * skins[k];  // each just under half its own skin
    ps.x[k] += d * std::cos(a);
    ps.y[k] += d * std::sin(a);
  }
  EXPECT_FALSE(nl.needsRebuild(ps));
  expectMatchesBruteForce(ps, nl, 4.0 * base, 4.0 * base);
  // A slow row moved beyond half its own (base) skin forces a rebuild, though it moved less
  // than half the largest skin.
  const std::size_t slow =
      static_cast<std::size_t>(std::find(skins.begin(), skins.end(), base) - skins.begin());
  ps.x[slow] += base;
  EXPECT_TRUE(nl.needsRebuild(ps));
}
