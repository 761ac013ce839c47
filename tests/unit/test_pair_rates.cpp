/// The vectorised pair loop gives the rates of a plain O(N²) evaluation of Oger et al. 2006
/// (18), (26), (14), the Molteni-Colagrossi density diffusion and the Riemann dissipation of
/// Zhang, Hu & Adams 2017, each as its paper writes it, in every combination (a faster loop
/// must give the same rates); the Riemann dissipation conserves momentum and only dissipates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "fluid/CubicSplineKernel.hpp"
#include "fluid/FluidSolver.hpp"

using namespace slamsph::fluid;

namespace {

struct Rates {
  std::vector<double> drho, ax, ay;
};

/// A jittered, graded cloud (h ratio 1.6 across it) with random velocities and densities, so
/// that pairs approach and recede, h_i ≠ h_j, and rows have different lengths (the padding of
/// the vector loop is exercised).
ParticleSet cloud() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ParticleSet ps;
  const double dx = 0.01;
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 30; ++j) {
      const double x = i * dx + 0.25 * dx * u(rng), y = j * dx + 0.25 * dx * u(rng);
      const double h = 1.23 * dx * (1.0 + 0.6 * x / (30 * dx));
      ps.addFluid(x, y, 2.0 * u(rng), 2.0 * u(rng), 1000.0 * (1.0 + 0.02 * u(rng)), h,
                  1000.0 * dx * dx * (1.0 + 0.1 * u(rng)), i * 30 + j);
    }
  }
  return ps;
}

/// Every fluid pair within 2·max(h_i, h_j), term by term as the paper writes them.
Rates bruteForce(const ParticleSet& p, const FluidParams& prm) {
  const std::size_t n = p.fluidCount();
  Rates r{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      const double dist = std::hypot(dx, dy);
      if (dist >= 2.0 * std::max(p.h[i], p.h[j])) continue;
      const double fi = CubicSplineKernel::gradFactor(dist, p.h[i]);
      const double fj = CubicSplineKernel::gradFactor(dist, p.h[j]);
      const double vdotr = (p.vx[i] - p.vx[j]) * dx + (p.vy[i] - p.vy[j]) * dy;
      const double hb = 0.5 * (p.h[i] + p.h[j]);
      const double den = dist * dist + 0.01 * hb * hb;
      // (18): dρ_i/dt = Σ m_j v_ij·∇_iW(h_i).
      r.drho[i] += p.m[j] * vdotr * fi;
      // Molteni & Colagrossi 2009: 2δc0 h̄ Σ (ρ_j − ρ_i) x_ji·∇_iW / (r² + 0.01h̄²) m_j/ρ_j.
      r.drho[i] += 2.0 * prm.delta * prm.eos.c0 * hb * (p.rho[j] - p.rho[i]) * (-fi * dist * dist) /
                   den * p.m[j] / p.rho[j];
      // (14): Π_ij = −α c̄ μ_ij / ρ̄, μ_ij = h̄ v_ij·x_ij / (r² + 0.01h̄²), when approaching.
      double pi_ij = 0.0;
      if (vdotr < 0.0) {
        const double mu = hb * vdotr / den;
        pi_ij = -prm.alpha * 0.5 * (p.c[i] + p.c[j]) * mu / (0.5 * (p.rho[i] + p.rho[j]));
      }
      // Zhang et al. 2017: P_d = β ρ_L ρ_R ΔU/(ρ_L + ρ_R), ΔU = (v_i − v_j)·e_ij with e_ij
      // from i to j, β = min(η max(ΔU, 0), c0), in −2 m_j P_d/(ρ_i ρ_j) ∇W̄.
      double riemann = 0.0;
      if (prm.riemann_eta > 0.0) {
        const double du = -vdotr / dist;
        const double beta = std::min(prm.riemann_eta * std::max(du, 0.0), prm.eos.c0);
        const double pd = beta * p.rho[i] * p.rho[j] * du / (p.rho[i] + p.rho[j]);
        riemann = 2.0 * pd / (p.rho[i] * p.rho[j]) * 0.5 * (fi + fj);
      }
      // (26): −Σ m_j (P_i/ρ_i² ∇W(h_i) + P_j/ρ_j² ∇W(h_j) + Π_ij ∇W̄).
      const double coef = p.p[i] / (p.rho[i] * p.rho[i]) * fi +
                          p.p[j] / (p.rho[j] * p.rho[j]) * fj + pi_ij * 0.5 * (fi + fj) + riemann;
      r.ax[i] -= p.m[j] * coef * dx;
      r.ay[i] -= p.m[j] * coef * dy;
    }
    r.ay[i] -= prm.gravity;
  }
  return r;
}

/// Largest |solver − brute force| of each rate, relative to the largest |brute force| of it.
void expectSameRates(double alpha, double delta, double gravity, double riemann_eta = 0.0) {
  FluidParams prm;
  prm.eos = {1000.0, 30.0, 7.0, 0.0};
  prm.alpha = alpha;
  prm.delta = delta;
  prm.riemann_eta = riemann_eta;
  prm.gravity = gravity;
  prm.skin = 0.003;
  FluidSolver solver(prm, cloud(), WallSet{});
  solver.evaluateRates(0.0);
  const Rates ref = bruteForce(solver.particles(), prm);
  const std::vector<double>* got[3] = {&solver.drho(), &solver.ax(), &solver.ay()};
  const std::vector<double>* want[3] = {&ref.drho, &ref.ax, &ref.ay};
  for (int q = 0; q < 3; ++q) {
    double err = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < want[q]->size(); ++i) {
      err = std::max(err, std::abs((*got[q])[i] - (*want[q])[i]));
      scale = std::max(scale, std::abs((*want[q])[i]));
    }
    ASSERT_GT(scale, 0.0);
    // Same terms, different summation order and FMA contraction: round-off of ~30 terms of
    // mixed sign, each ≤ the largest rate; 1e-11 of the largest rate is far above that and
    // far below any missing or doubled pair (≥ 1e-3 of it).
    EXPECT_LT(err, 1e-11 * scale) << "rate " << q << " alpha " << alpha << " delta " << delta
                                  << " eta " << riemann_eta;
  }
}

}  // namespace

TEST(PairRates, AllTermsMatchBruteForce) {
  expectSameRates(0.1, 0.1, 9.81);
}

TEST(PairRates, PressureOnlyMatchesBruteForce) {
  expectSameRates(0.0, 0.0, 0.0);
}

TEST(PairRates, ViscosityWithoutDiffusionMatchesBruteForce) {
  expectSameRates(0.1, 0.0, 0.0);
}

TEST(PairRates, DiffusionWithoutViscosityMatchesBruteForce) {
  expectSameRates(0.0, 0.1, 0.0);
}

TEST(PairRates, RiemannDissipationMatchesBruteForce) {
  expectSameRates(0.0, 0.0, 0.0, 3.0);
  // η = 10: the fastest pairs (approach speeds up to ~5 m/s) reach the limiter's cap c0 = 30.
  expectSameRates(0.0, 0.0, 0.0, 10.0);
}

TEST(PairRates, EveryTermTogetherMatchesBruteForce) {
  expectSameRates(0.1, 0.1, 9.81, 3.0);
}

TEST(PairRates, EveryCombinationOfOptionalTermsMatchesBruteForce) {
  // Each of the 2^3 sets of optional terms is its own compiled loop (fluid/terms/TermSet.hpp).
  for (int set = 0; set < 8; ++set) {
    expectSameRates((set & 1) ? 0.1 : 0.0, (set & 2) ? 0.1 : 0.0, 9.81, (set & 4) ? 3.0 : 0.0);
  }
}

TEST(PairRates, RiemannDissipationConservesMomentumAndDissipates) {
  // Its share of the rates (with it minus without) on the cloud: Σ m_i a_i = 0, as the term is
  // antisymmetric in (i, j), and Σ m_i v_i·a_i < 0, as it acts only against approach.
  FluidParams prm;
  prm.eos = {1000.0, 30.0, 7.0, 0.0};
  prm.skin = 0.003;
  FluidSolver off(prm, cloud(), WallSet{});
  off.evaluateRates(0.0);
  prm.riemann_eta = 3.0;
  FluidSolver on(prm, cloud(), WallSet{});
  on.evaluateRates(0.0);
  const ParticleSet& p = on.particles();
  double px = 0.0, py = 0.0, power = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < p.fluidCount(); ++i) {
    const double ax = on.ax()[i] - off.ax()[i], ay = on.ay()[i] - off.ay()[i];
    px += p.m[i] * ax;
    py += p.m[i] * ay;
    power += p.m[i] * (p.vx[i] * ax + p.vy[i] * ay);
    scale += p.m[i] * std::hypot(ax, ay);
  }
  ASSERT_GT(scale, 0.0);
  // Round-off of the pair sums only: 1e-10 of Σ m|a| is far below one unmatched pair.
  EXPECT_LT(std::abs(px), 1e-10 * scale);
  EXPECT_LT(std::abs(py), 1e-10 * scale);
  EXPECT_LT(power, 0.0);
}
