/// @file CaseWriter.cpp
/// resolvedCaseToml: one function per table, in the order of docs/case-format.md.
#include "apps/case/CaseWriter.hpp"

#include <array>
#include <charconv>
#include <cstdio>
#include <sstream>
#include <vector>

#include "apps/case/CaseLoader.hpp"
#include "apps/case/CaseSchema.hpp"

namespace slamsph::app {
namespace {

void writeNumber(std::ostream& out, std::string_view key, double value) {
  out << key << " = " << formatTomlNumber(value) << '\n';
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
  writeKeys(out, fluidKeys(), fluid);
  for (const FluidBlockConfig& block : fluid.blocks) {
    out << "\n[[fluid.block]]\n";
    writeNumber(out, "x_min_m", block.x_min_m);
    writeNumber(out, "x_max_m", block.x_max_m);
    writeNumber(out, "y_min_m", block.y_min_m);
    writeNumber(out, "y_max_m", block.y_max_m);
  }
}

/// `[TITLE]` and every key of its schema.
template <class S>
void writeSection(std::ostream& out, const char* title, const std::vector<Key<S>>& keys,
                  const S& section) {
  out << "\n[" << title << "]\n";
  writeKeys(out, keys, section);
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

void writeHull(std::ostream& out, const HullConfig& hull) {
  out << "\n[body.hull]\n";
  writeString(out, "shape", toString(hull.shape));
  writeKeys(out, wedgeKeys(), hull.wedge);
  writeKeys(out, cylinderKeys(), hull.cylinder);
  writeKeys(out, polygonKeys(), hull.polygon);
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
  writeString(out, "backend", toString(body.backend));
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
  writeSection(out, "physics", physicsKeys(), config.physics);
  writeSection(out, "tank", tankKeys(), config.tank);
  writeDomain(out, config.domain);
  writeSection(out, "time", timeKeys(), config.time);
  writeSection(out, "neighbours", neighbourKeys(), config.neighbours);
  writeSection(out, "loads", loadsKeys(), config.loads);
  writeSection(out, "output", outputKeys(), config.output);
  writeSection(out, "run", runKeys(), config.run);
  for (const BodyConfig& body : config.bodies)
    writeBody(out, body);
  for (const SensorConfig& sensor : config.sensors)
    writeSensor(out, sensor);
  for (const RefinementZoneConfig& zone : config.refinement) {
    out << "\n[[refinement]]\n";
    writeKeys(out, refinementKeys(), zone);
  }
  return out.str();
}

}  // namespace slamsph::app
