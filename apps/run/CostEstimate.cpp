/// @file CostEstimate.cpp
#include "apps/run/CostEstimate.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <numbers>

#include "apps/case/CaseError.hpp"
#include "apps/run/EntryKinematics.hpp"
#include "apps/run/Simulation.hpp"
#include "apps/scene/SceneBuilder.hpp"
#include "bodies/Angle.hpp"
#include "coupling/CoupledSystem.hpp"
#include "fluid/GradedLayout.hpp"
#include "fluid/TimeIntegrator.hpp"

namespace slamsph::app {
namespace {

using bodies::kDeg;
/// Beyond this many rings a layout is counted from its area instead of ring by ring.
constexpr double kMaxListedRings = 2.0e6;
/// Particles of the coarsened scene on which measureRate() times the steps.
constexpr double kCalibrationParticles = 20000.0;
/// Wall time measureRate() spends stepping [s].
constexpr double kCalibrationWall = 0.3;
/// Exponent of the fall of the rate with the particle count (cache effects): the resolution
/// studies of docs/validation/report give 2.76·10⁶ particle-steps/s at 31 557 particles and
/// 2.33·10⁶ at 194 323 on 2 threads, (194 323/31 557)^−0.09 = 0.85.
constexpr double kRateExponent = -0.09;

double roundedCount(double length, double dx) {
  return std::max(1.0, std::round(length / dx));
}

/// The graded half disc of Oger et al. 2006 §4.2 (fluid/GradedLayout.hpp), counted.
double gradedCount(const CaseConfig& cfg) {
  fluid::GradedLayoutParams gp;
  gp.h0 = cfg.fluid.h0_m;
  gp.h_over_dx = cfg.fluid.h_over_dx;
  gp.growth = cfg.fluid.growth;
  gp.basin_radius = cfg.tank.radius_m;
  gp.refined_radius = std::min(cfg.fluid.refined_radius_m, 0.999 * cfg.tank.radius_m);
  const double dx0 = gp.h0 / gp.h_over_dx;
  const double q = gp.growth;
  const double big_r = gp.basin_radius;
  const double n0 = std::min(std::round(gp.refined_radius / dx0), std::floor(big_r / dx0) - 1.0);
  const double r_edge = std::max(0.0, n0) * dx0;
  const double width = big_r - r_edge;
  const double graded_rings =
      q > 1.0 ? std::log1p((q - 1.0) * width / (q * dx0)) / std::log(q) : width / dx0;
  if (n0 + graded_rings < kMaxListedRings) {
    return static_cast<double>(fluid::gradedParticleCount(gp));
  }
  // Refined rings hold round(π(k + ½)) particles each: π·n0²/2 in all. The graded annulus is
  // counted as if its spacing grew linearly with the radius, Δx(r) = Δx0·q + (q − 1)(r − r_edge),
  // which the geometric rings follow: ∫ π r dr / Δx(r)².
  const double refined = 0.5 * std::numbers::pi * std::max(0.0, n0) * std::max(0.0, n0);
  double graded = 0.5 * std::numbers::pi * (big_r * big_r - r_edge * r_edge) / (dx0 * dx0);
  if (q > 1.0) {
    const double a = dx0 * q;
    const double b = q - 1.0;
    // ∫_0^W π (r_edge + s) / (a + b s)² ds
    const double u1 = a + b * width;
    const double c = r_edge - a / b;  // r_edge + s = c + (a + b s)/b
    graded = std::numbers::pi * (c / b * (1.0 / a - 1.0 / u1) + std::log(u1 / a) / (b * b));
  }
  return refined + graded;
}

/// The polar half disc (fluid/LatticeLayout.hpp): rings of spacing Δx.
double polarCount(const CaseConfig& cfg) {
  const double dx = cfg.fluid.h0_m / cfg.fluid.h_over_dx;
  const double radius = cfg.tank.radius_m;
  const double rings = std::floor(radius / dx + 1e-9);
  if (rings > kMaxListedRings) return 0.5 * std::numbers::pi * radius * radius / (dx * dx);
  double n = 0.0;
  for (double k = 0.0; k < rings; k += 1.0)
    n += roundedCount(std::numbers::pi * (radius - (k + 0.5) * dx), dx);
  return n;
}

/// Simulated time the ballistic start skips (a free fall onto the surface; see
/// coupling::CoupledSystem::ballisticDuration) [s].
double skippedTime(const CaseConfig& cfg) {
  double skip = std::numeric_limits<double>::infinity();
  bool any_free = false;
  for (const BodyConfig& body : cfg.bodies) {
    if (body.mode == BodyMode::Imposed || (body.mode == BodyMode::Free && body.omega_degs != 0.0))
      return 0.0;
    if (body.mode != BodyMode::Free) continue;
    any_free = true;
    const double gap = lowestPoint(body) - (surfaceHeight(cfg) + 2.0 * cfg.fluid.h0_m);
    if (gap <= 0.0) return 0.0;
    skip = std::min(skip, coupling::fallTime(gap, body.vy_ms, gravityOf(cfg)));
  }
  return any_free && std::isfinite(skip) ? std::min(skip, cfg.time.end_s) : 0.0;
}

/// The step the case's rule gives at the finest h with the flow speed `u` [s].
double stepAt(const CaseConfig& cfg, double u) {
  const double alpha = cfg.physics.artificial_viscosity ? cfg.physics.alpha : 0.0;
  const double speeds = cfg.time.step_rule == TimeStepRule::Oger2006
                            ? cfg.fluid.c0_ms * (1.0 + 0.6 * alpha)
                            : cfg.fluid.c0_ms + u;
  return std::min(cfg.time.cfl * cfg.fluid.h0_m / speeds, cfg.time.dt_max_s);
}

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
  return text;
}

}  // namespace

std::string describeDuration(double s) {
  char text[48];
  if (s < 120.0)
    std::snprintf(text, sizeof text, "%.3g s", s);
  else if (s < 7200.0)
    std::snprintf(text, sizeof text, "%.3g min", s / 60.0);
  else if (s < 2.0 * 86400.0)
    std::snprintf(text, sizeof text, "%.3g h", s / 3600.0);
  else
    std::snprintf(text, sizeof text, "%.3g days", s / 86400.0);
  return text;
}

double estimatedParticleCount(const CaseConfig& cfg) {
  switch (cfg.fluid.layout) {
    case LayoutKind::Blocks: {  // the lattice before any refinement zone splits it
      const double dx = latticeH(cfg.fluid) / cfg.fluid.h_over_dx;
      double n = 0.0;
      for (const FluidBlockConfig& b : cfg.fluid.blocks)
        n += roundedCount(b.x_max_m - b.x_min_m, dx) * roundedCount(b.y_max_m - b.y_min_m, dx);
      return n;
    }
    case LayoutKind::Graded:
      return gradedCount(cfg);
    case LayoutKind::HalfDiscPolar:
      return polarCount(cfg);
    case LayoutKind::HalfDiscLattice: {  // the lattice before any refinement zone splits it
      const double dx = latticeH(cfg.fluid) / cfg.fluid.h_over_dx;
      return 0.5 * std::numbers::pi * cfg.tank.radius_m * cfg.tank.radius_m / (dx * dx);
    }
  }
  return 0.0;
}

double expectedFlowSpeed(const CaseConfig& cfg) {
  const double g = gravityOf(cfg);
  double u = 0.0;
  if (cfg.fluid.layout == LayoutKind::Blocks) {
    for (const FluidBlockConfig& b : cfg.fluid.blocks)
      u = std::max(u, 2.0 * std::sqrt(g * (b.y_max_m - b.y_min_m)));
  }
  for (const BodyConfig& body : cfg.bodies) {
    double beta = 10.0 * kDeg;
    if (body.hull.shape == HullShapeKind::Wedge) {
      const double port = body.hull.wedge.port_deadrise_deg > 0.0
                              ? body.hull.wedge.port_deadrise_deg
                              : body.hull.wedge.deadrise_deg;
      beta = std::max(5.0, std::min(body.hull.wedge.deadrise_deg, port)) * kDeg;
    }
    u = std::max(u, bodySpeed(body, cfg) * std::numbers::pi / std::tan(beta));
  }
  return u;
}

double referenceRate(int threads, double particles, fluid::Integrator scheme) {
  // Particle steps per second of RK3 on the project's 2-core machine; a step costs in
  // proportion to its evaluations of the rates.
  const double fewer_evaluations = 3.0 / fluid::evaluationsPerStep(scheme);
  const double two_threads =
      fewer_evaluations * 2.4e6 * std::pow(std::max(particles, 1.0) / 1.0e5, kRateExponent);
  return threads >= 2 ? two_threads * (1.0 + 0.35 * (threads - 2) / 2.0) : 0.6 * two_threads;
}

CostEstimate estimateCost(const CaseConfig& cfg, int threads) {
  CostEstimate e;
  e.particles = estimatedParticleCount(cfg);
  e.memory_bytes = kBaseBytes + kBytesPerParticle * e.particles;
  e.flow_speed_ms = expectedFlowSpeed(cfg);
  e.dt_s = stepAt(cfg, e.flow_speed_ms);
  e.stepped_time_s = std::max(0.0, cfg.time.end_s - skippedTime(cfg));
  e.steps = std::ceil(e.stepped_time_s / e.dt_s);
  if (cfg.time.max_steps > 0) e.steps = std::min(e.steps, static_cast<double>(cfg.time.max_steps));
  e.threads = std::max(1, threads);
  e.rate = referenceRate(e.threads, e.particles, integrator(cfg));
  e.wall_s = e.particles * e.steps / e.rate;
  return e;
}

double memoryLimitBytes(const CaseConfig& cfg) {
  if (cfg.run.max_memory_gb > 0.0) return cfg.run.max_memory_gb * 1e9;
  const double physical =
      static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  return std::max(0.0, std::min(0.9 * physical, physical - 0.5e9));
}

void refuseIfTooLarge(const CaseConfig& cfg, const CostEstimate& e) {
  const double limit = memoryLimitBytes(cfg);
  if (e.memory_bytes <= limit) return;
  char particles[32];
  std::snprintf(particles, sizeof particles, "%.3g", e.particles);
  char steps[32];
  std::snprintf(steps, sizeof steps, "%.3g", e.steps);
  char h0[32];
  std::snprintf(h0, sizeof h0, "%g", cfg.fluid.h0_m);
  const std::string allowed =
      cfg.run.max_memory_gb > 0.0 ? "run.max_memory_gb" : "the physical memory less 10 %";
  throw CaseError({cfg.source_path, 0, "fluid.h0_m",
                   "the case needs about " + gigabytes(e.memory_bytes) + " of memory (" +
                       particles + " fluid particles at h0 = " + h0 + " m), more than the " +
                       gigabytes(limit) + " allowed (" + allowed + "); it would take about " +
                       steps + " steps, " + describeDuration(e.wall_s) + " on " +
                       std::to_string(e.threads) +
                       " thread(s). Raise fluid.h0_m, or run.max_memory_gb if the machine has "
                       "the memory"});
}

MeasuredRate measureRate(const CaseConfig& cfg, int threads) {
  MeasuredRate measured;
  try {
    CaseConfig coarse = cfg;
    const double n = estimatedParticleCount(cfg);
    if (n > kCalibrationParticles) coarse.fluid.h0_m *= std::sqrt(n / kCalibrationParticles);
    if (threads > 0) omp_set_num_threads(threads);
    Simulation sim(coarse);
    coupling::CoupledSystem& system = sim.system();
    // The step of (15) at the flow speed expected, as the run will take it: the fluid at rest
    // allows a longer one, over which the bodies would move further than in the run, and the
    // neighbour lists would be rebuilt more often than there.
    const double dt = std::min(sim.firstTimeStep(), stepAt(coarse, expectedFlowSpeed(coarse)));
    double t = 0.0;
    double particle_steps = 0.0;
    auto start = std::chrono::steady_clock::now();
    double elapsed = 0.0;
    for (int step = 0; step < 1000 && elapsed < kCalibrationWall; ++step) {
      if (step == 2) {  // the first steps build the lists and warm the caches: not timed
        start = std::chrono::steady_clock::now();
        particle_steps = 0.0;
      }
      system.beginStep(t, step);
      fluid::advance(system, integrator(coarse), t, dt);
      t += dt;
      system.pushMotion(t);
      particle_steps += static_cast<double>(sim.fluid().particles().fluidCount());
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if (elapsed > 0.0 && particle_steps > 0.0) {
      measured.rate = particle_steps / elapsed;
      measured.particles = static_cast<double>(sim.fluid().particles().fluidCount());
    }
  } catch (const std::exception&) {
    measured = {};  // the reference rate stands
  }
  return measured;
}

CostEstimate withMeasuredRate(CostEstimate e, const MeasuredRate& measured) {
  if (!(measured.rate > 0.0)) return e;
  e.rate = measured.rate * std::pow(e.particles / measured.particles, kRateExponent);
  e.rate_measured = true;
  e.wall_s = e.particles * e.steps / e.rate;
  return e;
}

std::string describeCost(const CostEstimate& e, double limit) {
  char text[512];
  std::snprintf(text, sizeof text,
                "# estimate: %.0f fluid particles, peak memory about %s (of %s allowed)\n"
                "# estimate: about %.0f steps (dt = %.3g s from (15) with a flow speed up to "
                "%.3g m/s, over %.6g s)\n",
                e.particles, gigabytes(e.memory_bytes).c_str(), gigabytes(limit).c_str(), e.steps,
                e.dt_s, e.flow_speed_ms, e.stepped_time_s);
  return text;
}

std::string describeWall(const CostEstimate& e) {
  char text[256];
  std::snprintf(text, sizeof text,
                "# estimate: wall time about %s on %d thread(s) at %.3g particle-steps/s (%s)\n",
                describeDuration(e.wall_s).c_str(), e.threads, e.rate,
                e.rate_measured ? "measured on this machine, on the case coarsened"
                                : "the rate of the project's 2-core machine");
  return text;
}

}  // namespace slamsph::app
