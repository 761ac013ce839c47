#include "coupling/NewtonEulerBodyDynamics.hpp"

namespace slamsph::coupling {

NewtonEulerBodyDynamics::NewtonEulerBodyDynamics(const RigidBodySpec& spec) : spec_(spec) {
  validateRigidBodySpec(spec_);
}

BodyAcceleration NewtonEulerBodyDynamics::accelerations(const BodyState&,
                                                        const bodies::Wrench2& w) {
  BodyAcceleration a;
  if (spec_.dofs.contains(Dof::X)) a.ax = w.fx / spec_.mass_kg_per_m;
  if (spec_.dofs.contains(Dof::Y)) a.ay = w.fy / spec_.mass_kg_per_m - spec_.gravity_ms2;
  if (spec_.dofs.contains(Dof::Theta)) a.alpha = w.mz / spec_.inertia_kgm2_per_m;
  return a;
}

}  // namespace slamsph::coupling
