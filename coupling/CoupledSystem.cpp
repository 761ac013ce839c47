#include "coupling/CoupledSystem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace slamsph::coupling {

CoupledSystem::CoupledSystem(fluid::FluidSolver& fluid, std::vector<CoupledBody> bodies,
                             const CouplingParams& prm)
    : fluid_(fluid), bodies_(std::move(bodies)), prm_(prm) {
  pushMotion(0.0);
}

void CoupledSystem::pushMotion(double t) {
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    CoupledBody& b = bodies_[k];
    if (b.mode == MotionMode::Imposed) {
      const ImposedVelocity v = b.imposed->velocityAt(t);
      b.state.vx = v.vx;
      b.state.vy = v.vy;
      b.state.omega = v.omega;
    }
    fluid_.setHullMotion(static_cast<int>(k), {b.state.pose(), b.state.twist()});
  }
}

double CoupledSystem::ballisticDuration(double surface_y, double clearance, double g) const {
  double t_skip = std::numeric_limits<double>::infinity();
  bool any_free = false;
  for (const CoupledBody& b : bodies_) {
    if (b.mode == MotionMode::Imposed) return 0.0;
    if (b.mode != MotionMode::Free) continue;
    if (b.state.omega != 0.0) return 0.0;
    any_free = true;
    double lowest = std::numeric_limits<double>::infinity();
    const bodies::Pose2 pose = b.state.pose();
    for (const bodies::Vec2& v : b.hull.vertices())
      lowest = std::min(lowest, pose.toWorld(v).y);
    const double gap = lowest - (surface_y + clearance);
    if (gap <= 0.0) return 0.0;
    t_skip = std::min(t_skip, fallTime(gap, b.state.vy, g));
  }
  return (any_free && std::isfinite(t_skip)) ? t_skip : 0.0;
}

double fallTime(double gap, double vy, double g) {
  // gap + v_y·T − g·T²/2 = 0 (v_y < 0 downwards), the positive root.
  return g > 0.0 ? (vy + std::sqrt(vy * vy + 2.0 * g * gap)) / g
                 : (vy < 0.0 ? -gap / vy : std::numeric_limits<double>::infinity());
}

double CoupledSystem::ballisticStart(double surface_y, double clearance, double g) {
  const double t_skip = ballisticDuration(surface_y, clearance, g);
  if (t_skip <= 0.0) return 0.0;
  for (CoupledBody& b : bodies_) {
    if (b.mode != MotionMode::Free) continue;
    const bool fy = b.dynamics->accelerations(b.state, {0.0, 0.0, 0.0}).ay != 0.0;
    b.state.x += b.state.vx * t_skip;
    b.state.y += b.state.vy * t_skip - (fy ? 0.5 * g * t_skip * t_skip : 0.0);
    if (fy) b.state.vy -= g * t_skip;
  }
  pushMotion(t_skip);
  return t_skip;
}

void CoupledSystem::beginStep(double t, long step) {
  fluid_.beginStep(t, step);
}

void CoupledSystem::saveState() {
  fluid_.saveState();
  saved_.resize(bodies_.size());
  for (std::size_t k = 0; k < bodies_.size(); ++k)
    saved_[k] = bodies_[k].state;
}

std::vector<std::uint32_t> CoupledSystem::nearHull(std::size_t k, double distance) const {
  const CoupledBody& b = bodies_[k];
  return fluid::nearHullCandidates(fluid_.particles(), b.hull, b.state.pose(), distance);
}

fluid::HullLoad CoupledSystem::pressureLoad(std::size_t k) const {
  const CoupledBody& b = bodies_[k];
  const auto rows = nearHull(k, prm_.force.sampling_distance_m);
  return fluid::hullPressureForce(fluid_.particles(), b.hull, b.state.pose(), prm_.force, rows);
}

void CoupledSystem::evaluateRates(double t) {
  pushMotion(t);
  fluid_.evaluateRates(t);
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    CoupledBody& b = bodies_[k];
    if (b.mode != MotionMode::Free) continue;
    const fluid::HullLoad load = pressureLoad(k);
    b.wrench = {load.fx, load.fy, load.mz};
    if (b.external) {
      const bodies::Wrench2 e = b.external(t, b.state);
      b.wrench.fx += e.fx;
      b.wrench.fy += e.fy;
      b.wrench.mz += e.mz;
    }
    b.acceleration = b.dynamics->accelerations(b.state, b.wrench);
  }
}

void CoupledSystem::stageUpdate(double a, double b_coef, double dt) {
  fluid_.stageUpdate(a, b_coef, dt);
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    CoupledBody& b = bodies_[k];
    if (b.mode == MotionMode::Fixed) continue;
    const BodyState& s0 = saved_[k];
    BodyState& s = b.state;
    // Position follows the stage velocity (imposed or free), as the fluid particles do.
    s.x = a * s0.x + b_coef * (s.x + dt * s.vx);
    s.y = a * s0.y + b_coef * (s.y + dt * s.vy);
    s.theta = a * s0.theta + b_coef * (s.theta + dt * s.omega);
    if (b.mode == MotionMode::Free) {
      s.vx = a * s0.vx + b_coef * (s.vx + dt * b.acceleration.ax);
      s.vy = a * s0.vy + b_coef * (s.vy + dt * b.acceleration.ay);
      s.omega = a * s0.omega + b_coef * (s.omega + dt * b.acceleration.alpha);
    }
  }
}

void CoupledSystem::symplecticCorrect(double dt) {
  fluid_.symplecticCorrect(dt);
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    CoupledBody& b = bodies_[k];
    if (b.mode == MotionMode::Fixed) continue;
    const BodyState& s0 = saved_[k];
    BodyState& s = b.state;
    if (b.mode == MotionMode::Free) {
      s = symplecticCorrected(s0, b.acceleration, dt);
    } else {  // imposed: s holds the velocity of t + ½Δt, set by the last evaluation
      s.x = s0.x + dt * s.vx;
      s.y = s0.y + dt * s.vy;
      s.theta = s0.theta + dt * s.omega;
    }
  }
}

}  // namespace slamsph::coupling

namespace slamsph::coupling {

void CoupledSystem::restoreStates(const std::vector<BodyState>& states, double t) {
  if (states.size() != bodies_.size()) {
    throw std::invalid_argument("restoring " + std::to_string(states.size()) +
                                " body states into a scene of " + std::to_string(bodies_.size()) +
                                " bodies");
  }
  for (std::size_t k = 0; k < bodies_.size(); ++k)
    bodies_[k].state = states[k];
  pushMotion(t);
}

}  // namespace slamsph::coupling
