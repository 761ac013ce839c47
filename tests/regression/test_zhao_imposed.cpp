/// Zhao, Faltinsen & Aarsnes (1996) 30° section on its measured drop velocity:
/// the vertical force per metre against ZFA's nonlinear 2-D computation for t < 15 ms, and
/// against the momentum-theory force on the same V(t) (an independent reference that does not
/// depend on reading ZFA's curve off a scan). The same check as tools/zhao_compare.py, at CI
/// resolution (h0 = 4 mm) with c0 = 160 m/s (at 80 m/s the contact line's Mach number, about
/// 0.2, costs 7–9 % of the force: docs/validation/results.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "apps/case/CaseLoader.hpp"
#include "apps/run/Simulation.hpp"
#include "apps/scene/SceneBuilder.hpp"
#include "fluid/TimeIntegrator.hpp"
#include "tests/common/CsvTable.hpp"

using namespace slamsph;

namespace {

/// Piecewise-linear V(t) of the reference CSV, its integral h(t) and, like tools/wagner.py, the
/// centred-difference slope at the samples, linear in between.
struct MeasuredVelocity {
  std::vector<double> t, v, a;

  explicit MeasuredVelocity(const test::Table& csv) : t(csv.at("t_s")), v(csv.at("V_mps")) {
    const std::size_t n = t.size();
    a.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? i : i + 1;
      a[i] = (v[hi] - v[lo]) / (t[hi] - t[lo]);
    }
  }
  static double lerp(const std::vector<double>& x, const std::vector<double>& y, double s) {
    const auto k =
        std::min<std::size_t>(std::upper_bound(x.begin(), x.end(), s) - x.begin(), x.size() - 1);
    const double w = (s - x[k - 1]) / (x[k] - x[k - 1]);
    return (1.0 - w) * y[k - 1] + w * y[k];
  }
  double depth(double s) const {  // trapezoid integral of the linear V: exact
    double h = 0.0;
    for (std::size_t k = 1; k < t.size() && t[k - 1] < s; ++k) {
      const double b = std::min(s, t[k]);
      h += 0.5 * (v[k - 1] + lerp(t, v, b)) * (b - t[k - 1]);
    }
    return h;
  }
  /// Momentum theory, F = d(m_a V)/dt with m_a = C ρ h² / 2 (tools/wagner.py momentum_force).
  double force(double s, double rho, double c) const {
    const double h = depth(s), vel = lerp(t, v, s);
    return c * rho * h * vel * vel + 0.5 * c * rho * h * h * lerp(t, a, s);
  }
};

}  // namespace

TEST(ZhaoImposed, ForceFollowsZfaAndMomentumTheoryBeforeKnuckleWetting) {
  const std::string root = SLAMSPH_SOURCE_DIR;
  const auto zfa =
      test::readCsv(root + "/docs/validation/reference/zhao1996_wedge30_force_fig15a.csv");
  const MeasuredVelocity measured(
      test::readCsv(root + "/docs/validation/reference/zhao1996_wedge30_velocity_fig15b.csv"));
  auto cfg = app::loadCase(root + "/cases/zhao_wedge_imposed.toml",
                           {"fluid.h0_m=0.004", "fluid.c0_ms=160", "time.end_s=0.01475"});
  app::Simulation sim(cfg);
  auto& sys = sim.system();
  // The case puts the keel at the still-water level at t = 0, the reference's time origin.
  std::vector<double> ts, fp, fg;
  double t = 0.0;
  while (t < cfg.time.end_s - 1e-12) {
    sys.beginStep();
    const double dt = std::min(sys.fluid().stableTimeStep(), cfg.time.end_s - t);
    fluid::advance(sys, app::integrator(cfg), t, dt);
    t += dt;
    sys.pushMotion(t);
    ts.push_back(t);
    fp.push_back(sys.pressureLoad(0).fy);
    fg.push_back(sys.fluid().ghostExchangeWrench(0).fy);
  }
  const double section_m = 0.2;              // ZFA plot the force on the 0.2 m measuring section
  const double reading = 250.0 / section_m;  // ±250 N: the by-eye reading of the scan
  const double rho = cfg.fluid.rho0_kgm3, c_sim = 13.83;  // similarity coefficient (30°)
  double worst_model = 0.0;
  for (std::size_t k = 0; k < zfa.at("t_s").size(); ++k) {
    const double tk = zfa.at("t_s")[k];
    if (tk <= 0.0 || tk >= 0.015) continue;
    // 0.5 ms means: the SPH force carries an acoustic ripple, the reference is a smooth line
    double sp = 0.0, sg = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < ts.size(); ++i) {
      if (std::abs(ts[i] - tk) > 0.25e-3) continue;
      sp += fp[i];
      sg += fg[i];
      ++n;
    }
    ASSERT_GT(n, 10) << "no samples around t = " << tk;
    sp /= n;
    sg /= n;
    const double ref = zfa.at("F_nonlinear2D_N")[k] / section_m;
    const double model = measured.force(tk, rho, c_sim);
    std::printf(
        "t = %4.1f ms  ZFA %6.0f  model %6.0f  pressure %6.0f (%+.3f, %+.3f)  ghost %6.0f "
        "(%+.3f, %+.3f) N/m\n",
        tk * 1e3, ref, model, sp, sp / ref - 1, sp / model - 1, sg, sg / ref - 1, sg / model - 1);
    // the 10 %, widened by the reference's own reading accuracy
    EXPECT_LE(std::abs(sp - ref), 0.10 * ref + reading) << "pressure estimate, t = " << tk;
    EXPECT_LE(std::abs(sg - ref), 0.10 * ref + reading) << "ghost estimate, t = " << tk;
    // the 10 % against the independent reference (no reading allowance needed)
    EXPECT_LE(std::abs(sp / model - 1), 0.10) << "pressure estimate, t = " << tk;
    EXPECT_LE(std::abs(sg / model - 1), 0.10) << "ghost estimate, t = " << tk;
    worst_model = std::max({worst_model, std::abs(sp / model - 1), std::abs(sg / model - 1)});
  }
  std::printf("worst deviation from momentum theory: %.3f\n", worst_model);
}
