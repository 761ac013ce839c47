#pragma once
/// @file CaseComparison.hpp
/// Field-by-field equality of case configurations (round trips of the case writer).

#include <gtest/gtest.h>

#include <string>

#include "apps/case/CaseConfig.hpp"

namespace slamsph::test {

using app::BodyConfig;
using app::CaseConfig;
using app::SensorConfig;

/// Every field of two bodies compared exactly.
inline void expectSameBody(const BodyConfig& a, const BodyConfig& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.hull.shape, b.hull.shape);
  EXPECT_EQ(a.hull.wedge.deadrise_deg, b.hull.wedge.deadrise_deg);
  EXPECT_EQ(a.hull.wedge.port_deadrise_deg, b.hull.wedge.port_deadrise_deg);
  EXPECT_EQ(a.hull.wedge.half_breadth_m, b.hull.wedge.half_breadth_m);
  EXPECT_EQ(a.hull.wedge.side_height_m, b.hull.wedge.side_height_m);
  EXPECT_EQ(a.hull.cylinder.radius_m, b.hull.cylinder.radius_m);
  EXPECT_EQ(a.hull.cylinder.segments, b.hull.cylinder.segments);
  EXPECT_EQ(a.hull.polygon.polygon_csv, b.hull.polygon.polygon_csv);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.heel_deg, b.heel_deg);
  EXPECT_EQ(a.cog_given, b.cog_given);
  EXPECT_EQ(a.cog_x_m, b.cog_x_m);
  EXPECT_EQ(a.cog_y_m, b.cog_y_m);
  EXPECT_EQ(a.mass_kg_per_m, b.mass_kg_per_m);
  EXPECT_EQ(a.inertia_kgm2_per_m, b.inertia_kgm2_per_m);
  EXPECT_EQ(a.radius_of_gyration_m, b.radius_of_gyration_m);
  EXPECT_EQ(a.density_kgm3, b.density_kgm3);
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.dofs, b.dofs);
  EXPECT_EQ(a.backend, b.backend);
  EXPECT_EQ(a.vx_ms, b.vx_ms);
  EXPECT_EQ(a.vy_ms, b.vy_ms);
  EXPECT_EQ(a.omega_degs, b.omega_degs);
  EXPECT_EQ(a.velocity_csv, b.velocity_csv);
  EXPECT_EQ(a.velocity_csv_down_positive, b.velocity_csv_down_positive);
}

/// Every field of two sensors compared exactly.
inline void expectSameSensor(const SensorConfig& a, const SensorConfig& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.body, b.body);
  EXPECT_EQ(a.z_m, b.z_m);
  EXPECT_EQ(a.s_m, b.s_m);
  EXPECT_EQ(a.side, b.side);
  EXPECT_EQ(a.width_m, b.width_m);
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.method, b.method);
}

/// Every field of two cases but source_path compared exactly (values must survive a round trip).
inline void expectSameCase(const CaseConfig& a, const CaseConfig& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.fluid.rho0_kgm3, b.fluid.rho0_kgm3);
  EXPECT_EQ(a.fluid.c0_ms, b.fluid.c0_ms);
  EXPECT_EQ(a.fluid.gamma, b.fluid.gamma);
  EXPECT_EQ(a.fluid.p0_pa, b.fluid.p0_pa);
  EXPECT_EQ(a.fluid.h0_m, b.fluid.h0_m);
  EXPECT_EQ(a.fluid.h_over_dx, b.fluid.h_over_dx);
  EXPECT_EQ(a.fluid.layout, b.fluid.layout);
  ASSERT_EQ(a.fluid.blocks.size(), b.fluid.blocks.size());
  for (std::size_t i = 0; i < a.fluid.blocks.size(); ++i) {
    EXPECT_EQ(a.fluid.blocks[i].x_min_m, b.fluid.blocks[i].x_min_m) << "block " << i;
    EXPECT_EQ(a.fluid.blocks[i].x_max_m, b.fluid.blocks[i].x_max_m) << "block " << i;
    EXPECT_EQ(a.fluid.blocks[i].y_min_m, b.fluid.blocks[i].y_min_m) << "block " << i;
    EXPECT_EQ(a.fluid.blocks[i].y_max_m, b.fluid.blocks[i].y_max_m) << "block " << i;
  }
  EXPECT_EQ(a.physics.gravity, b.physics.gravity);
  EXPECT_EQ(a.physics.gravity_ms2, b.physics.gravity_ms2);
  EXPECT_EQ(a.physics.artificial_viscosity, b.physics.artificial_viscosity);
  EXPECT_EQ(a.physics.alpha, b.physics.alpha);
  EXPECT_EQ(a.physics.density_diffusion, b.physics.density_diffusion);
  EXPECT_EQ(a.physics.delta, b.physics.delta);
  EXPECT_EQ(a.physics.riemann_dissipation, b.physics.riemann_dissipation);
  EXPECT_EQ(a.physics.riemann_eta, b.physics.riemann_eta);
  EXPECT_EQ(a.physics.ghost_pressure, b.physics.ghost_pressure);
  EXPECT_EQ(a.tank.shape, b.tank.shape);
  EXPECT_EQ(a.tank.width_m, b.tank.width_m);
  EXPECT_EQ(a.tank.height_m, b.tank.height_m);
  EXPECT_EQ(a.tank.radius_m, b.tank.radius_m);
  EXPECT_EQ(a.domain.given, b.domain.given);
  EXPECT_EQ(a.domain.x_min_m, b.domain.x_min_m);
  EXPECT_EQ(a.domain.x_max_m, b.domain.x_max_m);
  EXPECT_EQ(a.domain.y_min_m, b.domain.y_min_m);
  EXPECT_EQ(a.domain.y_max_m, b.domain.y_max_m);
  EXPECT_EQ(a.domain.margin_m, b.domain.margin_m);
  EXPECT_EQ(a.time.end_s, b.time.end_s);
  EXPECT_EQ(a.time.cfl, b.time.cfl);
  EXPECT_EQ(a.time.dt_max_s, b.time.dt_max_s);
  EXPECT_EQ(a.time.max_steps, b.time.max_steps);
  EXPECT_EQ(a.neighbours.skin_over_h0, b.neighbours.skin_over_h0);
  EXPECT_EQ(a.neighbours.sort_every, b.neighbours.sort_every);
  EXPECT_EQ(a.output.fields_every_s, b.output.fields_every_s);
  EXPECT_EQ(a.output.progress_every_s, b.output.progress_every_s);
  EXPECT_EQ(a.output.bodies_every_s, b.output.bodies_every_s);
  EXPECT_EQ(a.output.profile_times_s, b.output.profile_times_s);
  EXPECT_EQ(a.output.profile_points, b.output.profile_points);
  EXPECT_EQ(a.output.profile_sampling_k, b.output.profile_sampling_k);
  EXPECT_EQ(a.output.profile_width_m, b.output.profile_width_m);
  EXPECT_EQ(a.run.threads, b.run.threads);
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    SCOPED_TRACE("body " + std::to_string(i));
    expectSameBody(a.bodies[i], b.bodies[i]);
  }
  ASSERT_EQ(a.sensors.size(), b.sensors.size());
  for (std::size_t i = 0; i < a.sensors.size(); ++i) {
    SCOPED_TRACE("sensor " + std::to_string(i));
    expectSameSensor(a.sensors[i], b.sensors[i]);
  }
}

}  // namespace slamsph::test
