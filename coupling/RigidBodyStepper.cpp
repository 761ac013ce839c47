/// @file RigidBodyStepper.cpp
/// RK3 stages of a single rigid body (see RigidBodyStepper.hpp).

#include "coupling/RigidBodyStepper.hpp"

#include <utility>

namespace slamsph::coupling {

RigidBodyStepper::RigidBodyStepper(BodyDynamics& dynamics, WrenchFunction wrench,
                                   const BodyState& initial)
    : dynamics_(dynamics), wrench_(std::move(wrench)), state_(initial), saved_(initial) {}

void RigidBodyStepper::saveState() {
  saved_ = state_;
}

void RigidBodyStepper::evaluateRates(double t) {
  const bodies::Wrench2 w = wrench_ ? wrench_(t, state_) : bodies::Wrench2{};
  const BodyAcceleration acc = dynamics_.accelerations(state_, w);
  rate_ = {{state_.vx, state_.vy, state_.omega}, {acc.ax, acc.ay, acc.alpha}};
}

void RigidBodyStepper::stageUpdate(double a, double b, double dt) {
  const auto stage = [&](double u0, double u, double rate) { return a * u0 + b * (u + dt * rate); };
  BodyState next;
  next.x = stage(saved_.x, state_.x, rate_.x);
  next.y = stage(saved_.y, state_.y, rate_.y);
  next.theta = stage(saved_.theta, state_.theta, rate_.theta);
  next.vx = stage(saved_.vx, state_.vx, rate_.vx);
  next.vy = stage(saved_.vy, state_.vy, rate_.vy);
  next.omega = stage(saved_.omega, state_.omega, rate_.omega);
  state_ = next;
}

void RigidBodyStepper::symplecticCorrect(double dt) {
  state_ = symplecticCorrected(saved_, lastAcceleration(), dt);
}

}  // namespace slamsph::coupling
