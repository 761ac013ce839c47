/// Free fall without fluid through DART and the coupled integrators (RK3 and symplectic):
/// y(t) = y0 + v0·t − g·t²/2 to 1e-12 relative, in 1 DOF and in 3 DOF; and each coupled
/// integrator's order on a body held by a spring.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "bodies/HullShapes.hpp"
#include "coupling/CoupledSystem.hpp"
#include "fluid/TimeIntegrator.hpp"

using namespace slamsph;

namespace {
// One free body on a cylinder hull, no fluid particles: the coupled system alone.
class DryBodyScene {
 public:
  DryBodyScene(coupling::CoupledBody body, double y0)
      : fluid_(params(), fluid::ParticleSet{}, walls(body.hull, y0)) {
    std::vector<coupling::CoupledBody> bodies;
    bodies.push_back(std::move(body));
    coupling::CouplingParams cp;
    cp.force.sampling_distance_m = 0.01;
    cp.force.max_gap_m = 0.002;
    system_ = std::make_unique<coupling::CoupledSystem>(fluid_, std::move(bodies), cp);
  }
  coupling::CoupledSystem& system() { return *system_; }

 private:
  static fluid::FluidParams params() {
    fluid::FluidParams prm;
    prm.skin = 0.001;
    return prm;
  }
  static fluid::WallSet walls(const bodies::HullPolygon& hull, double y0) {
    fluid::WallSet w;
    w.addHull(hull.vertices(), {{0.0, y0, 0.0}, 0, 0, 0});
    return w;
  }
  fluid::FluidSolver fluid_;
  std::unique_ptr<coupling::CoupledSystem> system_;
};

double fallAndCompare(coupling::DofSet dofs, fluid::Integrator scheme) {
  const double g = 9.81, y0 = 1.3, v0 = -0.7, vx0 = 0.4;
  coupling::CoupledBody body{"c", bodies::makeCylinder(0.1, 32)};
  body.mode = coupling::MotionMode::Free;
  body.dynamics = coupling::makeBodyDynamics(coupling::availableBodyBackends().front(),
                                             {60.0, 0.3, g, dofs, "c"});
  body.state = {0.0, y0, 0.0, dofs.contains(coupling::Dof::X) ? vx0 : 0.0, v0, 0.0};
  DryBodyScene scene(std::move(body), y0);
  coupling::CoupledSystem& sys = scene.system();
  double t = 0.0, worst = 0.0;
  const double dt = 1e-3;
  for (int k = 0; k < 400; ++k) {
    sys.beginStep();
    fluid::advance(sys, scheme, t, dt);
    t += dt;
    const auto& s = sys.bodies()[0].state;
    const double y_exact = y0 + v0 * t - 0.5 * g * t * t;
    worst = std::max(worst, std::abs(s.y - y_exact) / std::abs(y_exact));
    if (dofs.contains(coupling::Dof::X)) {
      worst = std::max(worst, std::abs(s.x - vx0 * t) / (std::abs(vx0 * t) + 1.0));
    }
    worst = std::max(worst, std::abs(s.vy - (v0 - g * t)) / std::abs(v0 - g * t));
  }
  return worst;
}
}  // namespace

TEST(CoupledFreeFall, OneDofMatchesTheParabola) {
  // Both schemes integrate a constant acceleration exactly: only round-off remains.
  for (const auto scheme : {fluid::Integrator::Rk3Ssp, fluid::Integrator::Symplectic})
    EXPECT_LT(fallAndCompare(coupling::DofSet{coupling::Dof::Y}, scheme), 1e-12);
}

TEST(CoupledFreeFall, ThreeDofMatchesTheParabola) {
  for (const auto scheme : {fluid::Integrator::Rk3Ssp, fluid::Integrator::Symplectic})
    EXPECT_LT(fallAndCompare(coupling::DofSet::all(), scheme), 1e-12);
}

namespace {
// A 1-DOF body on a linear spring, through the coupled system (no fluid particles):
// m·y'' = −k·(y − y_eq) − m·g, exact solution about the shifted equilibrium.
double springError(int steps, fluid::Integrator scheme) {
  const double m = 2.0, k = 50.0, g = 9.81, y_eq = 1.0, y0 = 1.2, t_end = 1.0;
  const double w = std::sqrt(k / m), y_rest = y_eq - m * g / k;
  coupling::CoupledBody body{"spring", bodies::makeCylinder(0.05, 16)};
  body.mode = coupling::MotionMode::Free;
  body.dynamics = coupling::makeBodyDynamics(coupling::availableBodyBackends().front(),
                                             {m, 0.01, g, coupling::DofSet{coupling::Dof::Y}, "s"});
  body.state = {0.0, y0, 0.0, 0.0, 0.0, 0.0};
  body.external = [=](double, const coupling::BodyState& s) {
    return bodies::Wrench2{0.0, -k * (s.y - y_eq), 0.0};
  };
  DryBodyScene scene(std::move(body), y0);
  coupling::CoupledSystem& sys = scene.system();
  const double dt = t_end / steps;
  for (int n = 0; n < steps; ++n)
    fluid::advance(sys, scheme, n * dt, dt);
  const double exact = y_rest + (y0 - y_rest) * std::cos(w * t_end);
  return std::abs(sys.bodies()[0].state.y - exact);
}
}  // namespace

TEST(CoupledIntegrator, IsThirdOrderOnASpring) {
  const auto rk3 = fluid::Integrator::Rk3Ssp;
  const double e1 = springError(100, rk3), e2 = springError(200, rk3), e3 = springError(400, rk3);
  EXPECT_GE(e1 / e2, 7.0);  // third order: 8 when dt halves; ≥ 7 leaves room for round-off
  EXPECT_GE(e2 / e3, 7.0);
  EXPECT_LE(e1 / e2, 9.0);
}

TEST(CoupledIntegrator, SymplecticIsSecondOrderOnASpring) {
  const auto sym = fluid::Integrator::Symplectic;
  const double e1 = springError(100, sym), e2 = springError(200, sym), e3 = springError(400, sym);
  EXPECT_GE(e1 / e2, 3.6);  // second order: 4 when dt halves; 3.6 leaves room for higher terms
  EXPECT_GE(e2 / e3, 3.6);
  EXPECT_LE(e1 / e2, 4.4);  // and not third order (the wrong scheme would pass the bound above)
}
