#include "apps/scene/BodyBuilder.hpp"

#include "apps/case/BodyGeometry.hpp"
#include "bodies/Angle.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slamsph::app {

namespace {
using bodies::kDeg;
}

coupling::CoupledBody buildBody(const BodyConfig& b, double gravity_ms2) {
  const bodies::HullPolygon shape = hullInShapeFrame(b);
  const bodies::Vec2 g = centreOfGravity(b, shape);
  coupling::CoupledBody body{b.name, shape.translated({-g.x, -g.y})};
  // The reference point (hull-frame origin) is placed at (x_m, y_m), heeled about it.
  const bodies::Pose2 ref{b.x_m, b.y_m, b.heel_deg * kDeg};
  const bodies::Vec2 g_world = ref.toWorld(g);
  body.state = {{g_world.x, g_world.y, ref.theta}, {b.vx_ms, b.vy_ms, b.omega_degs * kDeg}};
  switch (b.mode) {
    case BodyMode::Fixed:
      body.mode = coupling::MotionMode::Fixed;
      body.state.vx = body.state.vy = body.state.omega = 0.0;
      break;
    case BodyMode::Imposed:
      body.mode = coupling::MotionMode::Imposed;
      if (b.velocity_csv.empty()) {
        body.imposed = coupling::ImposedMotion::constant({b.vx_ms, b.vy_ms, b.omega_degs * kDeg});
      } else {
        coupling::VelocityCsvOptions opt;
        opt.vertical_sign = b.velocity_csv_down_positive
                                ? coupling::VerticalVelocitySign::DownPositive
                                : coupling::VerticalVelocitySign::UpPositive;
        body.imposed = coupling::ImposedMotion::fromCsv(b.velocity_csv, opt);
      }
      break;
    case BodyMode::Free: {
      body.mode = coupling::MotionMode::Free;
      const bodies::MassProperties mp = bodyMassProperties(b, shape);
      coupling::RigidBodySpec spec;
      spec.mass_kg_per_m = mp.mass_kg_per_m;
      // A body without rotation needs no inertia; DART still wants a positive one.
      spec.inertia_kgm2_per_m =
          mp.inertia_kgm2_per_m > 0.0 ? mp.inertia_kgm2_per_m : mp.mass_kg_per_m * 1e-2;
      spec.gravity_ms2 = gravity_ms2;
      spec.dofs = coupling::parseDofSet(b.dofs);
      spec.name = b.name;
      body.dynamics = coupling::makeBodyDynamics(b.backend, spec);
      // Velocities of locked degrees of freedom stay zero.
      if (!spec.dofs.contains(coupling::Dof::X)) body.state.vx = 0.0;
      if (!spec.dofs.contains(coupling::Dof::Y)) body.state.vy = 0.0;
      if (!spec.dofs.contains(coupling::Dof::Theta)) body.state.omega = 0.0;
      break;
    }
  }
  return body;
}

std::vector<coupling::CoupledBody> buildBodies(const CaseConfig& cfg) {
  std::vector<coupling::CoupledBody> out;
  const double g = cfg.physics.gravity ? cfg.physics.gravity_ms2 : 0.0;
  for (const BodyConfig& b : cfg.bodies)
    out.push_back(buildBody(b, g));
  return out;
}

}  // namespace slamsph::app
