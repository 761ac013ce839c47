#include "apps/scene/SceneBuilder.hpp"

#include <algorithm>
#include <limits>

#include "fluid/GradedLayout.hpp"
#include "fluid/LatticeLayout.hpp"

namespace slamsph::app {

fluid::Integrator integrator(const CaseConfig& cfg) {
  return cfg.time.integrator == TimeIntegrator::Symplectic ? fluid::Integrator::Symplectic
                                                           : fluid::Integrator::Rk3Ssp;
}

namespace {

/// The `[[refinement]]` zones as the fluid's zones; a hull band's hull is its body's index
/// (the hulls are added in the order of the bodies).
std::vector<fluid::RefinementZone> refinementZones(const CaseConfig& cfg) {
  std::vector<fluid::RefinementZone> zones;
  for (const RefinementZoneConfig& c : cfg.refinement) {
    fluid::RefinementZone z;
    z.h_m = c.h_m;
    if (c.zone == RefinementZoneKind::HullBand) {
      z.kind = fluid::RefinementZone::Kind::HullBand;
      for (std::size_t k = 0; k < cfg.bodies.size(); ++k) {
        if (cfg.bodies[k].name == c.body) z.hull = static_cast<int>(k);
      }
      z.band_m = c.band_m;
    } else {
      z.x_m = c.x_m;
      z.y_m = c.y_m;
      z.vx_ms = c.vx_ms;
      z.vy_ms = c.vy_ms;
      z.radius_m = c.radius_m;
    }
    zones.push_back(z);
  }
  return zones;
}

/// The still-water level of the hydrostatic reference, or −∞ where it is off: the top of the
/// lowest fluid block (a higher block's surface lies above it, where nothing changes), or y = 0
/// for the basin layouts.
double hydrostaticLevel(const CaseConfig& cfg) {
  const bool on =
      cfg.physics.pressure_reference == PressureReference::Hydrostatic ||
      (cfg.physics.pressure_reference == PressureReference::Auto && !cfg.refinement.empty());
  if (!on) return -std::numeric_limits<double>::infinity();
  if (cfg.fluid.layout != LayoutKind::Blocks) return 0.0;
  double level = std::numeric_limits<double>::infinity();
  for (const FluidBlockConfig& b : cfg.fluid.blocks)
    level = std::min(level, b.y_max_m);
  return cfg.fluid.blocks.empty() ? -std::numeric_limits<double>::infinity() : level;
}

}  // namespace

fluid::FluidParams fluidParams(const CaseConfig& cfg) {
  fluid::FluidParams prm;
  prm.eos = {cfg.fluid.rho0_kgm3, cfg.fluid.c0_ms, cfg.fluid.gamma, cfg.fluid.p0_pa};
  prm.gravity = cfg.physics.gravity ? cfg.physics.gravity_ms2 : 0.0;
  prm.alpha = cfg.physics.artificial_viscosity ? cfg.physics.alpha : 0.0;
  prm.delta = cfg.physics.density_diffusion == DensityDiffusion::MolteniColagrossi
                  ? cfg.physics.delta
                  : 0.0;
  prm.riemann_eta = cfg.physics.riemann_dissipation ? cfg.physics.riemann_eta : 0.0;
  prm.wall_push_out = cfg.physics.wall_push_out;
  prm.wall_push_out_every_stage = cfg.physics.wall_push_out_every_stage;
  switch (cfg.physics.particle_shifting) {
    case ParticleShifting::Sun2017:
      prm.shifting = fluid::ShiftingRule::Sun2017;
      break;
    case ParticleShifting::Lind2012:
      prm.shifting = fluid::ShiftingRule::Lind2012;
      break;
    case ParticleShifting::None:
      prm.shifting = fluid::ShiftingRule::None;
      break;
  }
  prm.shifting_correction = cfg.physics.shifting_correction;
  prm.shifting_lind_a = cfg.physics.shifting_lind_a;
  prm.h_over_dx = cfg.fluid.h_over_dx;
  prm.ghost_pressure = cfg.physics.ghost_pressure == GhostPressureRule::Hydrostatic
                           ? fluid::GhostPressure::Hydrostatic
                           : fluid::GhostPressure::Copy;
  prm.skin = cfg.neighbours.skin_over_h0 * cfg.fluid.h0_m;
  prm.skin_velocity_max = cfg.neighbours.skin_velocity_max;
  prm.sort_every = cfg.neighbours.sort_every;
  prm.cfl = cfg.time.cfl;
  prm.step_rule = cfg.time.step_rule == TimeStepRule::Oger2006 ? fluid::StepRule::Oger2006
                                                               : fluid::StepRule::SoundPlusSpeed;
  prm.domain = domainBox(cfg);
  prm.refinement_zones = refinementZones(cfg);
  prm.hydrostatic_level = hydrostaticLevel(cfg);
  prm.refinement_every = cfg.fluid.refinement_every;
  prm.refinement_growth = cfg.fluid.growth > 1.0 ? cfg.fluid.growth : 1.03;
  if (cfg.physics.refinement_fronts == RefinementFronts::Buffers && !prm.refinement_zones.empty()) {
    // The finest zone's lattice: the split levels are h_min·2^k (the loader checks the lattice).
    double h_min = prm.refinement_zones.front().h_m;
    for (const fluid::RefinementZone& z : prm.refinement_zones)
      h_min = std::min(h_min, z.h_m);
    prm.level_buffers = true;
    prm.level_buffer.dx_ref = h_min / cfg.fluid.h_over_dx;
    prm.level_buffer.m_ref =
        cfg.fluid.rho0_kgm3 * prm.level_buffer.dx_ref * prm.level_buffer.dx_ref;
  }
  return prm;
}

fluid::WallSet tankWalls(const CaseConfig& cfg) {
  switch (cfg.tank.shape) {
    case TankShape::Rectangle:
      return fluid::WallSet::rectangularTank(cfg.tank.width_m, cfg.tank.height_m);
    case TankShape::HalfDisc:
      return fluid::WallSet::halfDiscBasin(cfg.tank.radius_m);
    case TankShape::None:
      break;
  }
  return {};
}

fluid::DomainBox domainBox(const CaseConfig& cfg) {
  if (cfg.domain.given) {
    return {cfg.domain.x_min_m, cfg.domain.x_max_m, cfg.domain.y_min_m, cfg.domain.y_max_m};
  }
  const double m = cfg.domain.margin_m;
  switch (cfg.tank.shape) {
    case TankShape::Rectangle:
      return {-m, cfg.tank.width_m + m, -m, cfg.tank.height_m + m};
    case TankShape::HalfDisc:
      return {-cfg.tank.radius_m - m, cfg.tank.radius_m + m, -cfg.tank.radius_m - m,
              cfg.tank.radius_m + m};
    case TankShape::None:
      break;
  }
  return {-1e9, 1e9, -1e9, 1e9};
}

fluid::ParticleSet initialParticles(const CaseConfig& cfg) {
  fluid::ParticleSet ps;
  const fluid::TaitEos eos(fluidParams(cfg).eos);
  fluid::LayoutParams lp;
  lp.h = cfg.fluid.h0_m;
  lp.h_over_dx = cfg.fluid.h_over_dx;
  lp.gravity = cfg.physics.gravity ? cfg.physics.gravity_ms2 : 0.0;
  switch (cfg.fluid.layout) {
    case LayoutKind::Blocks:
      lp.h = latticeH(cfg.fluid);
      for (const FluidBlockConfig& b : cfg.fluid.blocks) {
        lp.surface_y = b.y_max_m;
        fluid::fillRectangle(ps, eos, lp, b.x_min_m, b.x_max_m, b.y_min_m, b.y_max_m);
      }
      break;
    case LayoutKind::Graded: {
      fluid::GradedLayoutParams gp;
      gp.h0 = cfg.fluid.h0_m;
      gp.h_over_dx = cfg.fluid.h_over_dx;
      gp.growth = cfg.fluid.growth;
      gp.refined_radius = std::min(cfg.fluid.refined_radius_m, 0.999 * cfg.tank.radius_m);
      gp.basin_radius = cfg.tank.radius_m;
      gp.gravity = lp.gravity;
      fluid::fillGradedHalfDisc(ps, eos, gp);
      break;
    }
    case LayoutKind::HalfDiscPolar:
      lp.surface_y = 0.0;
      fluid::fillHalfDiscPolar(ps, eos, lp, cfg.tank.radius_m);
      break;
    case LayoutKind::HalfDiscLattice:
      lp.surface_y = 0.0;
      lp.h = latticeH(cfg.fluid);
      fluid::fillHalfDiscLattice(ps, eos, lp, cfg.tank.radius_m);
      break;
  }
  return ps;
}

fluid::FluidSolver buildFluid(const CaseConfig& cfg,
                              const std::vector<coupling::CoupledBody>& bodies) {
  fluid::WallSet walls = tankWalls(cfg);
  for (const coupling::CoupledBody& b : bodies) {
    walls.addHull(b.hull.vertices(), {b.state.pose(), b.state.twist()});
  }
  fluid::FluidSolver solver(fluidParams(cfg), initialParticles(cfg), std::move(walls));
  if (!bodies.empty()) solver.removeInsideHulls();
  return solver;
}

fluid::FluidSolver buildFluid(const CaseConfig& cfg) {
  return buildFluid(cfg, {});
}

coupling::CouplingParams couplingParams(const CaseConfig& cfg) {
  coupling::CouplingParams prm;
  const double dx = cfg.fluid.h0_m / cfg.fluid.h_over_dx;
  prm.force.sampling_distance_m = cfg.loads.sampling_k * cfg.fluid.h0_m;  // (41)-(42), d = k·h0
  prm.force.max_gap_m = 2.0 * dx;
  prm.force.gravity_mps2 = cfg.physics.gravity ? cfg.physics.gravity_ms2 : 0.0;
  return prm;
}

}  // namespace slamsph::app
