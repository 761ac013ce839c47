/// @file CaseWriter.cpp
/// resolvedCaseToml: one function per table, in the order of docs/case-format.md.
#include "apps/case/CaseWriter.hpp"

#include <array>
#include <charconv>
#include <cstdio>
#include <sstream>
#include <vector>

#include "apps/case/CaseLoader.hpp"

namespace slamsph::app {
namespace {

void writeNumber(std::ostream& out, std::string_view key, double value) {
  out << key << " = " << formatTomlNumber(value) << '\n';
}
void writeInteger(std::ostream& out, std::string_view key, long value) {
  out << key << " = " << value << '\n';
}
void writeBool(std::ostream& out, std::string_view key, bool value) {
  out << key << " = " << (value ? "true" : "false") << '\n';
}
void writeString(std::ostream& out, std::string_view key, std::string_view value) {
  out << key << " = " << tomlQuoted(value) << '\n';
}
void writeNumbers(std::ostream& out, std::string_view key, const std::vector<double>& values) {
  out << key << " = [";
  for (std::size_t i = 0; i < values.size(); ++i)
    out << (i == 0 ? "" : ", ") << formatTomlNumber(values[i]);
  out << "]\n";
}
void writeStrings(std::ostream& out, std::string_view key, const std::vector<std::string>& values) {
  out << key << " = [";
  for (std::size_t i = 0; i < values.size(); ++i)
    out << (i == 0 ? "" : ", ") << tomlQuoted(values[i]);
  out << "]\n";
}

void writeFluid(std::ostream& out, const FluidConfig& fluid) {
  out << "\n[fluid]\n";
  writeNumber(out, "rho0_kgm3", fluid.rho0_kgm3);
  writeNumber(out, "c0_ms", fluid.c0_ms);
  writeNumber(out, "gamma", fluid.gamma);
  writeNumber(out, "p0_pa", fluid.p0_pa);
  writeNumber(out, "h0_m", fluid.h0_m);
  writeNumber(out, "h_over_dx", fluid.h_over_dx);
  writeString(out, "layout", toString(fluid.layout));
  writeNumber(out, "growth", fluid.growth);
  writeNumber(out, "refined_radius_m", fluid.refined_radius_m);
  for (const FluidBlockConfig& block : fluid.blocks) {
    out << "\n[[fluid.block]]\n";
    writeNumber(out, "x_min_m", block.x_min_m);
    writeNumber(out, "x_max_m", block.x_max_m);
    writeNumber(out, "y_min_m", block.y_min_m);
    writeNumber(out, "y_max_m", block.y_max_m);
  }
}

void writePhysics(std::ostream& out, const PhysicsConfig& physics) {
  out << "\n[physics]\n";
  writeBool(out, "gravity", physics.gravity);
  writeNumber(out, "gravity_ms2", physics.gravity_ms2);
  writeBool(out, "artificial_viscosity", physics.artificial_viscosity);
  writeNumber(out, "alpha", physics.alpha);
  writeString(out, "density_diffusion", toString(physics.density_diffusion));
  writeNumber(out, "delta", physics.delta);
  writeString(out, "ghost_pressure", toString(physics.ghost_pressure));
  writeBool(out, "wall_push_out", physics.wall_push_out);
}

void writeTank(std::ostream& out, const TankConfig& tank) {
  out << "\n[tank]\n";
  writeString(out, "shape", toString(tank.shape));
  writeNumber(out, "width_m", tank.width_m);
  writeNumber(out, "height_m", tank.height_m);
  writeNumber(out, "radius_m", tank.radius_m);
}

void writeDomain(std::ostream& out, const DomainConfig& domain) {
  out << "\n[domain]\n";
  if (domain.given) {
    writeNumber(out, "x_min_m", domain.x_min_m);
    writeNumber(out, "x_max_m", domain.x_max_m);
    writeNumber(out, "y_min_m", domain.y_min_m);
    writeNumber(out, "y_max_m", domain.y_max_m);
  } else {
    out << "# limits not given: the tank's bounding box enlarged by margin_m\n";
  }
  writeNumber(out, "margin_m", domain.margin_m);
}

void writeTimeNeighboursOutputRun(std::ostream& out, const CaseConfig& config) {
  out << "\n[time]\n";
  writeNumber(out, "end_s", config.time.end_s);
  writeNumber(out, "cfl", config.time.cfl);
  writeString(out, "step_rule", toString(config.time.step_rule));
  writeNumber(out, "dt_max_s", config.time.dt_max_s);
  writeInteger(out, "max_steps", config.time.max_steps);
  out << "\n[neighbours]\n";
  writeNumber(out, "skin_over_h0", config.neighbours.skin_over_h0);
  writeNumber(out, "skin_velocity_max", config.neighbours.skin_velocity_max);
  writeInteger(out, "sort_every", config.neighbours.sort_every);
  out << "\n[loads]\n";
  writeNumber(out, "sampling_k", config.loads.sampling_k);
  out << "\n[output]\n";
  writeNumber(out, "fields_every_s", config.output.fields_every_s);
  writeNumber(out, "progress_every_s", config.output.progress_every_s);
  writeNumber(out, "bodies_every_s", config.output.bodies_every_s);
  writeNumbers(out, "profile_times_s", config.output.profile_times_s);
  writeInteger(out, "profile_points", config.output.profile_points);
  writeNumber(out, "checkpoint_every_s", config.output.checkpoint_every_s);
  writeNumber(out, "checkpoint_every_wall_s", config.output.checkpoint_every_wall_s);
  out << "\n[run]\n";
  writeInteger(out, "threads", config.run.threads);
  writeNumber(out, "density_min_ratio", config.run.density_min_ratio);
  writeNumber(out, "density_max_ratio", config.run.density_max_ratio);
  writeNumber(out, "mach_limit", config.run.mach_limit);
  writeInteger(out, "mach_limit_steps", config.run.mach_limit_steps);
  writeNumber(out, "hull_penetration_limit_over_h", config.run.hull_penetration_limit_over_h);
  writeNumber(out, "max_memory_gb", config.run.max_memory_gb);
  writeBool(out, "allow_overlapping_bodies", config.run.allow_overlapping_bodies);
}

void writeHull(std::ostream& out, const HullConfig& hull) {
  out << "\n[body.hull]\n";
  writeString(out, "shape", toString(hull.shape));
  writeNumber(out, "deadrise_deg", hull.deadrise_deg);
  writeNumber(out, "port_deadrise_deg", hull.port_deadrise_deg);
  writeNumber(out, "half_breadth_m", hull.half_breadth_m);
  writeNumber(out, "side_height_m", hull.side_height_m);
  writeNumber(out, "radius_m", hull.radius_m);
  writeInteger(out, "segments", hull.segments);
  writeString(out, "polygon_csv", hull.polygon_csv);
}

void writeBody(std::ostream& out, const BodyConfig& body) {
  out << "\n[[body]]\n";
  writeString(out, "name", body.name);
  writeNumber(out, "x_m", body.x_m);
  writeNumber(out, "y_m", body.y_m);
  writeNumber(out, "heel_deg", body.heel_deg);
  if (body.cog_given) {
    writeNumbers(out, "cog_m", {body.cog_x_m, body.cog_y_m});
  } else {
    out << "# cog_m not given: the centroid of the section\n";
  }
  writeNumber(out, "mass_kg_per_m", body.mass_kg_per_m);
  writeNumber(out, "inertia_kgm2_per_m", body.inertia_kgm2_per_m);
  writeNumber(out, "radius_of_gyration_m", body.radius_of_gyration_m);
  writeNumber(out, "density_kgm3", body.density_kgm3);
  writeString(out, "mode", toString(body.mode));
  writeStrings(out, "dofs", body.dofs);
  writeNumber(out, "vx_ms", body.vx_ms);
  writeNumber(out, "vy_ms", body.vy_ms);
  writeNumber(out, "omega_degs", body.omega_degs);
  writeString(out, "velocity_csv", body.velocity_csv);
  writeString(out, "velocity_csv_sign", velocityCsvSignName(body.velocity_csv_down_positive));
  writeHull(out, body.hull);
}

void writeSensor(std::ostream& out, const SensorConfig& sensor) {
  out << "\n[[sensor]]\n";
  writeString(out, "name", sensor.name);
  writeString(out, "body", sensor.body);
  if (sensor.z_m >= 0.0) writeNumber(out, "z_m", sensor.z_m);
  if (sensor.s_m >= 0.0) writeNumber(out, "s_m", sensor.s_m);
  writeString(out, "side", sensorSideName(sensor.side));
  writeNumber(out, "width_m", sensor.width_m);
  writeNumber(out, "k", sensor.k);
  writeString(out, "method", toString(sensor.method));
}

}  // namespace

std::string formatTomlNumber(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), result.ptr);
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text;
}

std::string tomlQuoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto code = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (code < 0x20 || code == 0x7f) {
      std::array<char, 8> escape{};
      std::snprintf(escape.data(), escape.size(), "\\u%04x", static_cast<unsigned>(code));
      out += escape.data();
    } else {
      out += c;
    }
  }
  return out + '"';
}

std::string resolvedCaseToml(const CaseConfig& config) {
  std::ostringstream out;
  out << "# Resolved case: every key with its value, defaults filled in (docs/case-format.md).\n";
  writeString(out, "name", config.name);
  writeFluid(out, config.fluid);
  writePhysics(out, config.physics);
  writeTank(out, config.tank);
  writeDomain(out, config.domain);
  writeTimeNeighboursOutputRun(out, config);
  for (const BodyConfig& body : config.bodies)
    writeBody(out, body);
  for (const SensorConfig& sensor : config.sensors)
    writeSensor(out, sensor);
  return out.str();
}

}  // namespace slamsph::app
