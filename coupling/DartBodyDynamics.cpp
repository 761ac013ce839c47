/// @file DartBodyDynamics.cpp
/// DART backend of BodyDynamics: the only translation unit of the project that includes DART.
///
/// DART is used as a forward-dynamics oracle only (Oger et al. 2006 §5-7): each call sets the
/// skeleton's positions and velocities from the state, applies the wrench about G and gravity,
/// and reads back the generalized accelerations. DART never steps (World::step is first
/// order); the project's RK3 owns time. No dart::simulation::World is used, because
/// World::addSkeleton overwrites the skeleton gravity: the gravity (0, −g, 0) is set on the
/// skeleton itself.
///
/// Skeletons, per free DOF set (the 2-D plane is x–y of DART's world, body-frame origin at G so
/// the centre-of-mass offset is zero; Izz = I_G and Ixx = Iyy = I_G, irrelevant in-plane):
///   {x} or {y}          one PrismaticJoint along world x or y;
///   {theta}             one RevoluteJoint about world z through G;
///   {x, y}              one TranslationalJoint2D in the XY plane (no rotation: θ is locked
///                       by construction, not by a constraint);
///   {x, y, theta}       one PlanarJoint with setXYPlane: coordinates (x, y, θ), world frame;
///   {x, theta}/{y, theta} a PrismaticJoint carrying a first body of mass m/2, then a
///                       RevoluteJoint about z carrying the loaded body of mass m/2 and
///                       inertia I_G at the same origin G: the translational mass is m/2 + m/2
///                       = m exactly and the rotational inertia I_G, since G is on the axis.
/// A constrained coordinate is not represented: with G at the body-frame origin and an
/// isotropic inertia tensor, the accelerations do not depend on it.

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Inertia.hpp>
#include <dart/dynamics/PlanarJoint.hpp>
#include <dart/dynamics/PrismaticJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/TranslationalJoint2D.hpp>

#include "coupling/DartBodyDynamics.hpp"

namespace slamsph::coupling {
namespace {

/// Inertia of a body with its centre of mass at the body-frame origin G.
dart::dynamics::Inertia inertiaAtOrigin(double mass, double moment) {
  return dart::dynamics::Inertia(mass, Eigen::Vector3d::Zero(),
                                 moment * Eigen::Matrix3d::Identity());
}

/// World unit vector of a translational DOF.
Eigen::Vector3d axisOf(Dof d) {
  return d == Dof::X ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
}

/// Component of the state along one DOF: position (x, y, θ) or its rate.
double positionOf(const BodyState& s, Dof d) {
  return d == Dof::X ? s.x : (d == Dof::Y ? s.y : s.theta);
}
double velocityOf(const BodyState& s, Dof d) {
  return d == Dof::X ? s.vx : (d == Dof::Y ? s.vy : s.omega);
}

/// A planar rigid body as a DART skeleton; see the file comment for the joints.
class DartBodyDynamics final : public BodyDynamics {
 public:
  explicit DartBodyDynamics(const RigidBodySpec& spec)
      : skeleton_(dart::dynamics::Skeleton::create(spec.name)) {
    skeleton_->setGravity(Eigen::Vector3d(0.0, -spec.gravity_ms2, 0.0));
    const double m = spec.mass_kg_per_m;
    const double inertia = spec.inertia_kgm2_per_m;
    const DofSet dofs = spec.dofs;
    const bool has_x = dofs.contains(Dof::X);
    const bool has_y = dofs.contains(Dof::Y);
    const bool has_theta = dofs.contains(Dof::Theta);
    double body_mass = m;

    if (has_x && has_y && has_theta) {
      auto [joint, body] = skeleton_->createJointAndBodyNodePair<dart::dynamics::PlanarJoint>();
      joint->setXYPlane();
      body_ = body;
      coordinates_ = {Dof::X, Dof::Y, Dof::Theta};
    } else if (has_x && has_y) {
      auto [joint, body] =
          skeleton_->createJointAndBodyNodePair<dart::dynamics::TranslationalJoint2D>();
      joint->setXYPlane();
      body_ = body;
      coordinates_ = {Dof::X, Dof::Y};
    } else if (has_theta && (has_x || has_y)) {
      const Dof translation = has_x ? Dof::X : Dof::Y;
      auto [slider, carriage] =
          skeleton_->createJointAndBodyNodePair<dart::dynamics::PrismaticJoint>();
      slider->setAxis(axisOf(translation));
      slider->setName(spec.name + "_slider");  // unique names before the second pair
      carriage->setName(spec.name + "_carriage");
      carriage->setInertia(inertiaAtOrigin(0.5 * m, inertia));
      auto [hinge, body] =
          skeleton_->createJointAndBodyNodePair<dart::dynamics::RevoluteJoint>(carriage);
      hinge->setAxis(Eigen::Vector3d::UnitZ());
      body_ = body;
      body_mass = 0.5 * m;  // the other half is the carriage's
      coordinates_ = {translation, Dof::Theta};
    } else if (has_theta) {
      auto [joint, body] = skeleton_->createJointAndBodyNodePair<dart::dynamics::RevoluteJoint>();
      joint->setAxis(Eigen::Vector3d::UnitZ());
      body_ = body;
      coordinates_ = {Dof::Theta};
    } else {
      const Dof translation = has_x ? Dof::X : Dof::Y;
      auto [joint, body] = skeleton_->createJointAndBodyNodePair<dart::dynamics::PrismaticJoint>();
      joint->setAxis(axisOf(translation));
      body_ = body;
      coordinates_ = {translation};
    }
    body_->setInertia(inertiaAtOrigin(body_mass, inertia));
    body_->setName(spec.name);
  }

  BodyAcceleration accelerations(const BodyState& s, const bodies::Wrench2& w) override {
    const auto n = static_cast<Eigen::Index>(coordinates_.size());
    Eigen::VectorXd q(n), dq(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      q[i] = positionOf(s, coordinates_[static_cast<std::size_t>(i)]);
      dq[i] = velocityOf(s, coordinates_[static_cast<std::size_t>(i)]);
    }
    skeleton_->setPositions(q);
    skeleton_->setVelocities(dq);
    // Loads after the pose: DART converts world-frame loads to the body frame when they are
    // set. setExtForce replaces the whole stored wrench, so the torque is set after it.
    skeleton_->clearExternalForces();
    body_->setExtForce(Eigen::Vector3d(w.fx, w.fy, 0.0), Eigen::Vector3d::Zero(),
                       /*isForceLocal=*/false, /*isOffsetLocal=*/true);
    body_->setExtTorque(Eigen::Vector3d(0.0, 0.0, w.mz), /*isLocal=*/false);
    skeleton_->computeForwardDynamics();
    const Eigen::VectorXd ddq = skeleton_->getAccelerations();

    BodyAcceleration a;
    for (Eigen::Index i = 0; i < n; ++i) {
      const Dof d = coordinates_[static_cast<std::size_t>(i)];
      (d == Dof::X ? a.ax : (d == Dof::Y ? a.ay : a.alpha)) = ddq[i];
    }
    return a;
  }

 private:
  dart::dynamics::SkeletonPtr skeleton_;      ///< the body (and carriage, for a chain)
  dart::dynamics::BodyNode* body_ = nullptr;  ///< node that carries G and receives the loads
  std::vector<Dof> coordinates_;              ///< DOF of each generalized coordinate, in order
};

}  // namespace

std::unique_ptr<BodyDynamics> makeDartBody(const RigidBodySpec& spec) {
  validateRigidBodySpec(spec);
  return std::make_unique<DartBodyDynamics>(spec);
}

}  // namespace slamsph::coupling
