/// @file BodyDynamics.cpp
/// The body-dynamics interface: the spec checks and the backend factory.

#include "coupling/BodyDynamics.hpp"

#include <cmath>
#include <stdexcept>

#include "coupling/NewtonEulerBodyDynamics.hpp"
#ifdef SLAMSPH_HAVE_DART
#include "coupling/DartBodyDynamics.hpp"
#endif

namespace slamsph::coupling {

BodyDynamics::~BodyDynamics() = default;

void validateRigidBodySpec(const RigidBodySpec& spec) {
  const std::string who = "rigid body '" + spec.name + "': ";
  if (!std::isfinite(spec.mass_kg_per_m) || spec.mass_kg_per_m <= 0.0) {
    throw std::invalid_argument(who + "mass per unit length must be finite and positive, got " +
                                std::to_string(spec.mass_kg_per_m));
  }
  if (!std::isfinite(spec.inertia_kgm2_per_m) || spec.inertia_kgm2_per_m <= 0.0) {
    throw std::invalid_argument(who + "moment of inertia must be finite and positive, got " +
                                std::to_string(spec.inertia_kgm2_per_m));
  }
  if (!std::isfinite(spec.gravity_ms2) || spec.gravity_ms2 < 0.0) {
    throw std::invalid_argument(who + "gravity must be finite and non-negative, got " +
                                std::to_string(spec.gravity_ms2));
  }
  if (spec.dofs.empty()) {
    throw std::invalid_argument(who + "at least one degree of freedom must be free");
  }
}

std::vector<BodyBackend> availableBodyBackends() {
#ifdef SLAMSPH_HAVE_DART
  return {BodyBackend::Dart, BodyBackend::NewtonEuler};
#else
  return {BodyBackend::NewtonEuler};
#endif
}

BodyBackend defaultBodyBackend() {
  return availableBodyBackends().front();
}

std::unique_ptr<BodyDynamics> makeBodyDynamics(BodyBackend backend, const RigidBodySpec& spec) {
  switch (backend) {
    case BodyBackend::Dart:
#ifdef SLAMSPH_HAVE_DART
      return makeDartBody(spec);
#else
      throw std::runtime_error("rigid body '" + spec.name +
                               "': this build has no DART (install libdart-dev and rebuild, or "
                               "use backend \"newton_euler\")");
#endif
    case BodyBackend::NewtonEuler:
      return std::make_unique<NewtonEulerBodyDynamics>(spec);
  }
  throw std::logic_error("unknown body backend");
}

}  // namespace slamsph::coupling
