/// The contract every rigid-body backend passes (coupling/BodyDynamics.hpp), with the RK3
/// adaptor: spec checks, gravity only in a_y, a pure moment spins up at α = M/I, an offset force
/// gives its moment, a constant wrench is integrated exactly (RK3 is exact for a quadratic), a
/// free fall follows the ballistic law, and a spring converges at third order. Run for each
/// backend this build has (DART and the Newton-Euler equations).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "coupling/BodyDynamics.hpp"
#include "coupling/BodyState.hpp"
#include "coupling/RigidBodyStepper.hpp"
#include "fluid/Rk3Ssp.hpp"

namespace {
using slamsph::bodies::Wrench2;
using slamsph::coupling::BodyAcceleration;
using slamsph::coupling::BodyBackend;
using slamsph::coupling::BodyDynamics;
using slamsph::coupling::BodyState;
using slamsph::coupling::Dof;
using slamsph::coupling::DofSet;
using slamsph::coupling::RigidBodySpec;
using slamsph::coupling::RigidBodyStepper;

constexpr double kG = 9.81;

RigidBodySpec spec(DofSet dofs, double g = kG) {
  RigidBodySpec s;
  s.mass_kg_per_m = 2.5;
  s.inertia_kgm2_per_m = 0.7;
  s.gravity_ms2 = g;
  s.dofs = dofs;
  s.name = "test";
  return s;
}

/// Every non-empty DOF set.
std::vector<DofSet> allDofSets() {
  return {{Dof::X},
          {Dof::Y},
          {Dof::Theta},
          {Dof::X, Dof::Y},
          {Dof::X, Dof::Theta},
          {Dof::Y, Dof::Theta},
          DofSet::all()};
}

/// |a − b| ≤ rel·scale, printed with the DOF set on failure.
void expectRel(double actual, double expected, double rel, double scale, DofSet dofs,
               const char* what) {
  EXPECT_LE(std::abs(actual - expected), rel * scale)
      << what << " for dofs {" << toString(dofs) << "}: " << actual << " vs " << expected;
}

/// Every test below runs once per backend of the build.
class BodyDynamicsContract : public ::testing::TestWithParam<BodyBackend> {
 protected:
  /// A body of the backend under test.
  std::unique_ptr<BodyDynamics> make(const RigidBodySpec& s) const {
    return slamsph::coupling::makeBodyDynamics(GetParam(), s);
  }
};

}  // namespace

TEST(DofSet, ParsesNames) {
  using slamsph::coupling::parseDofSet;
  EXPECT_EQ(parseDofSet({"y"}), DofSet{Dof::Y});
  EXPECT_EQ(parseDofSet({"theta", "x"}), (DofSet{Dof::X, Dof::Theta}));
  EXPECT_EQ(parseDofSet({"x", "y", "theta"}), DofSet::all());
  EXPECT_EQ(parseDofSet({"x", "y", "theta"}).count(), 3);
  EXPECT_TRUE(parseDofSet({}).empty());
  EXPECT_THROW(parseDofSet({"z"}), std::invalid_argument);
  EXPECT_THROW(parseDofSet({"y", "y"}), std::invalid_argument);
  EXPECT_EQ(toString(DofSet::all()), "x, y, theta");
}

TEST_P(BodyDynamicsContract, RejectsInvalidSpecs) {
  RigidBodySpec s = spec(DofSet::all());
  s.mass_kg_per_m = 0.0;
  EXPECT_THROW(make(s), std::invalid_argument);
  s = spec(DofSet::all());
  s.inertia_kgm2_per_m = -1.0;
  EXPECT_THROW(make(s), std::invalid_argument);
  s = spec(DofSet::all());
  s.mass_kg_per_m = std::nan("");
  EXPECT_THROW(make(s), std::invalid_argument);
  s = spec(DofSet::all());
  s.gravity_ms2 = -9.81;
  EXPECT_THROW(make(s), std::invalid_argument);
  EXPECT_THROW(make(spec(DofSet{})), std::invalid_argument);
}

// Gravity enters a_y only; x and θ see nothing, whatever the pose and the velocities.
TEST_P(BodyDynamicsContract, GravityOnlyInAy) {
  const BodyState s{0.3, -1.2, 0.8, 1.5, -2.0, 3.0};
  for (DofSet dofs : allDofSets()) {
    auto body = make(spec(dofs));
    const BodyAcceleration a = body->accelerations(s, Wrench2{});
    const double ay = dofs.contains(Dof::Y) ? -kG : 0.0;
    // Round-off only: one articulated-body pass on O(1) numbers.
    expectRel(a.ay, ay, 1e-12, kG, dofs, "a_y");
    EXPECT_LE(std::abs(a.ax), 1e-12 * kG) << toString(dofs);
    EXPECT_LE(std::abs(a.alpha), 1e-12 * kG) << toString(dofs);
  }
}

// θ'' = M/I_G (Oger et al. 2006 §5), with no gyroscopic coupling into x, y in the plane.
TEST_P(BodyDynamicsContract, PureMomentGivesAlphaEqualsMOverI) {
  const double m_z = 3.2;
  const BodyState s{0.3, -1.2, 0.8, 1.5, -2.0, 3.0};
  for (DofSet dofs : {DofSet::all(), DofSet{Dof::Theta}, DofSet{Dof::Y, Dof::Theta}}) {
    const RigidBodySpec sp = spec(dofs, 0.0);
    auto body = make(sp);
    const BodyAcceleration a = body->accelerations(s, Wrench2{0.0, 0.0, m_z});
    const double expected = m_z / sp.inertia_kgm2_per_m;
    // Round-off only: one articulated-body pass.
    expectRel(a.alpha, expected, 1e-12, expected, dofs, "alpha");
    EXPECT_LE(std::abs(a.ax), 1e-12 * expected);
    EXPECT_LE(std::abs(a.ay), 1e-12 * expected);
  }
}

// A force F at the world point G + r is F plus the moment r × F about G.
TEST_P(BodyDynamicsContract, OffsetForceGivesMatchingAngularAcceleration) {
  const double fx = 4.0, fy = -7.5, rx = 0.35, ry = -0.2;
  const Wrench2 w{fx, fy, rx * fy - ry * fx};
  const BodyState s{0.1, 0.2, -0.6, 0.0, 0.0, 1.0};
  for (DofSet dofs : {DofSet::all(), DofSet{Dof::Theta}}) {
    const RigidBodySpec sp = spec(dofs);
    auto body = make(sp);
    const BodyAcceleration a = body->accelerations(s, w);
    const double m = sp.mass_kg_per_m, inertia = sp.inertia_kgm2_per_m;
    const double alpha = (rx * fy - ry * fx) / inertia;
    // Round-off only.
    expectRel(a.alpha, alpha, 1e-12, std::abs(alpha), dofs, "alpha");
    if (dofs.contains(Dof::X)) {
      expectRel(a.ax, fx / m, 1e-12, std::abs(fx / m), dofs, "a_x");
      expectRel(a.ay, fy / m - kG, 1e-12, std::abs(fy / m - kG), dofs, "a_y");
    } else {
      EXPECT_EQ(a.ax, 0.0);
      EXPECT_EQ(a.ay, 0.0);
    }
  }
}

// Free fall under a constant wrench: each coordinate is quadratic in t, which RK3 integrates
// exactly, so x, y, θ and their rates match the closed form to round-off, for every DOF set.
TEST_P(BodyDynamicsContract, ConstantWrenchFreeFallIsExactWithRk3) {
  const Wrench2 w{1.7, -0.9, 0.45};
  const BodyState free0{0.5, 10.0, 0.2, 0.8, 0.4, -1.1};
  const double dt = 0.01;
  const int steps = 100;
  for (DofSet dofs : allDofSets()) {
    const RigidBodySpec sp = spec(dofs);
    auto body = make(sp);
    // Constrained DOFs start at rest (their accelerations are 0 by contract).
    BodyState s0 = free0;
    if (!dofs.contains(Dof::X)) s0.vx = 0.0;
    if (!dofs.contains(Dof::Y)) s0.vy = 0.0;
    if (!dofs.contains(Dof::Theta)) s0.omega = 0.0;
    const double ax = dofs.contains(Dof::X) ? w.fx / sp.mass_kg_per_m : 0.0;
    const double ay = dofs.contains(Dof::Y) ? w.fy / sp.mass_kg_per_m - kG : 0.0;
    const double alpha = dofs.contains(Dof::Theta) ? w.mz / sp.inertia_kgm2_per_m : 0.0;
    RigidBodyStepper stepper(
        *body, [&](double, const BodyState&) { return w; }, s0);
    for (int k = 0; k < steps; ++k) {
      slamsph::fluid::rk3Step(stepper, k * dt, dt);
      const double t = (k + 1) * dt;
      const BodyState& s = stepper.state();
      const auto quad = [t](double u0, double v0, double acc, double& u, double& v, double& sc) {
        u = u0 + v0 * t + 0.5 * acc * t * t;
        v = v0 + acc * t;
        sc = std::abs(u0) + std::abs(v0 * t) + std::abs(0.5 * acc * t * t);
      };
      double u, v, scale;
      // 1e-12 relative: RK3 is exact for a quadratic; only round-off over 100 steps remains.
      quad(s0.x, s0.vx, ax, u, v, scale);
      expectRel(s.x, u, 1e-12, scale, dofs, "x");
      expectRel(s.vx, v, 1e-12, std::abs(s0.vx) + std::abs(ax * t), dofs, "vx");
      quad(s0.y, s0.vy, ay, u, v, scale);
      expectRel(s.y, u, 1e-12, scale, dofs, "y");
      expectRel(s.vy, v, 1e-12, std::abs(s0.vy) + std::abs(ay * t), dofs, "vy");
      quad(s0.theta, s0.omega, alpha, u, v, scale);
      expectRel(s.theta, u, 1e-12, scale, dofs, "theta");
      expectRel(s.omega, v, 1e-12, std::abs(s0.omega) + std::abs(alpha * t), dofs, "omega");
    }
  }
}

// Free fall without any load: y = y0 + v0·t − g·t²/2 in 1 and 3 DOF.
TEST_P(BodyDynamicsContract, FreeFallMatchesBallisticLaw) {
  for (DofSet dofs : {DofSet{Dof::Y}, DofSet::all()}) {
    auto body = make(spec(dofs));
    const double y0 = 2.0, v0 = 3.0, dt = 0.005;
    RigidBodyStepper stepper(*body, {}, BodyState{0.0, y0, 0.0, 0.0, v0, 0.0});
    for (int k = 0; k < 200; ++k)
      slamsph::fluid::rk3Step(stepper, k * dt, dt);
    const double t = 200 * dt;
    const double y = y0 + v0 * t - 0.5 * kG * t * t;
    // 1e-12 relative: RK3 is exact for a quadratic (y(1 s) = 0.095, so relative to |y|).
    EXPECT_LE(std::abs(stepper.state().y - y), 1e-12 * std::abs(y)) << toString(dofs);
    EXPECT_LE(std::abs(stepper.state().vy - (v0 - kG * t)), 1e-12 * std::abs(v0 - kG * t));
    EXPECT_EQ(stepper.state().x, 0.0);
    EXPECT_EQ(stepper.state().theta, 0.0);
  }
}

namespace {
/// |y(T) − y_exact(T)| for a heave spring fy = −k(y − y_eq), N RK3 steps.
double springError(BodyBackend backend, double g, int steps) {
  RigidBodySpec sp = spec(DofSet{Dof::Y}, g);
  const double m = sp.mass_kg_per_m;
  const double omega_n = 2.0 * std::numbers::pi;  // natural frequency [rad/s]
  const double k = m * omega_n * omega_n;
  const double y_eq = 0.5, y0 = 0.8, v0 = -0.3, t_end = 1.5;
  auto body = slamsph::coupling::makeBodyDynamics(backend, sp);
  RigidBodyStepper stepper(
      *body,
      [&](double, const BodyState& s) {
        return Wrench2{0.0, -k * (s.y - y_eq), 0.0};
      },
      BodyState{0.0, y0, 0.0, 0.0, v0, 0.0});
  const double dt = t_end / steps;
  for (int n = 0; n < steps; ++n)
    slamsph::fluid::rk3Step(stepper, n * dt, dt);
  const double y_static = y_eq - m * g / k;  // equilibrium under gravity
  const double y_exact = y_static + (y0 - y_static) * std::cos(omega_n * t_end) +
                         v0 / omega_n * std::sin(omega_n * t_end);
  return std::abs(stepper.state().y - y_exact);
}
}  // namespace

TEST_P(BodyDynamicsContract, SpringConvergesAtThirdOrder) {
  for (double g : {0.0, kG}) {
    const double e1 = springError(GetParam(), g, 60), e2 = springError(GetParam(), g, 120),
                 e3 = springError(GetParam(), g, 240);
    // Third order: ratio → 8 when dt halves; ≥ 7 leaves room for round-off; second order gives 4.
    EXPECT_GE(e1 / e2, 7.0) << "g = " << g;
    EXPECT_GE(e2 / e3, 7.0) << "g = " << g;
    EXPECT_LE(e1 / e2, 9.0) << "g = " << g;  // and not better than third order by accident
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, BodyDynamicsContract,
                         ::testing::ValuesIn(slamsph::coupling::availableBodyBackends()),
                         [](const ::testing::TestParamInfo<BodyBackend>& info) {
                           return info.param == BodyBackend::Dart ? "Dart" : "NewtonEuler";
                         });
