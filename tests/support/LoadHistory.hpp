#pragma once
/// @file LoadHistory.hpp
/// The vertical load on body 0 of a case by both estimates, sampled at fixed instants while the
/// case is stepped as `slamsph run` steps it (its integrator, the step cut to land on each
/// instant): what the regression tests of the wedge entries compare with their references.

#include <algorithm>
#include <vector>

#include "apps/case/CaseConfig.hpp"
#include "apps/run/Simulation.hpp"
#include "apps/scene/SceneBuilder.hpp"
#include "fluid/TimeIntegrator.hpp"

namespace slamsph::testing_support {

/// F_y(t) of body 0 by the pressure integration and by the ghost exchange.
struct LoadHistory {
  std::vector<double> t;         ///< sample instants [s]
  std::vector<double> pressure;  ///< pressure-integration estimate [N/m]
  std::vector<double> ghost;     ///< ghost-exchange estimate [N/m]
};

/// Steps `cfg` to its end time and samples the loads every `every_s` from `from_s` on.
inline LoadHistory sampleLoads(const app::CaseConfig& cfg, double every_s, double from_s) {
  app::Simulation sim(cfg);
  auto& sys = sim.system();
  LoadHistory h;
  double t = 0.0;
  double next = every_s;
  while (t < cfg.time.end_s - 1e-12) {
    sys.beginStep();
    const double dt = std::min(sys.fluid().stableTimeStep(), next - t);
    fluid::advance(sys, app::integrator(cfg), t, dt);
    t += dt;
    sys.pushMotion(t);
    if (t < next - 1e-12) continue;
    next += every_s;
    if (t < from_s - 1e-9) continue;
    h.t.push_back(t);
    h.pressure.push_back(sys.pressureLoad(0).fy);
    h.ghost.push_back(sys.fluid().ghostExchangeWrench(0).fy);
  }
  return h;
}

}  // namespace slamsph::testing_support
