/// @file CaseLoader.cpp
/// Case-file reading: one function per table, each range check next to its key (writing:
/// CaseWriter.cpp).
#include "apps/case/CaseLoader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <type_traits>

#include <toml++/toml.h>

#include "apps/case/CaseError.hpp"
#include "apps/case/CaseOverrides.hpp"
#include "apps/case/CaseSchema.hpp"
#include "apps/case/CaseValidation.hpp"
#include "apps/case/CaseWriter.hpp"
#include "apps/case/TableReader.hpp"

namespace slamsph::app {
namespace {

/// "a number > NAME = VALUE": the expectation of a bound that another key sets.
std::string above(std::string_view name, double value) {
  return "a number > " + std::string(name) + " = " + formatTomlNumber(value);
}

// ---- range-checked reads ---------------------------------------------------------------------

template <class T>
constexpr const char* kindOf() {
  return std::is_integral_v<T> ? "an integer" : "a number";
}

template <class T>
void readPositive(TableReader& reader, std::string_view key, T& out) {
  if (reader.read(key, out)) reader.expect(out > T{0}, key, std::string(kindOf<T>()) + " > 0");
}

template <class T>
void readNonNegative(TableReader& reader, std::string_view key, T& out) {
  if (reader.read(key, out)) reader.expect(out >= T{0}, key, std::string(kindOf<T>()) + " >= 0");
}

void readName(TableReader& reader, std::string& name) {
  if (!reader.read("name", name)) return;
  const bool usable = !name.empty() && name != "." && name != ".." &&
                      name.find_first_of("/\\") == std::string::npos;
  reader.expect(usable, "name",
                "a non-empty name without '/' or '\\' (it names the output folder)");
}

// ---- tables ------------------------------------------------------------------------------------

FluidBlockConfig readBlock(TableReader reader) {
  FluidBlockConfig block;
  reader.read("x_min_m", block.x_min_m);
  reader.read("x_max_m", block.x_max_m);
  reader.read("y_min_m", block.y_min_m);
  reader.read("y_max_m", block.y_max_m);
  reader.finish();
  reader.expect(block.x_max_m > block.x_min_m, "x_max_m", above("x_min_m", block.x_min_m));
  reader.expect(block.y_max_m > block.y_min_m, "y_max_m", above("y_min_m", block.y_min_m));
  return block;
}

FluidConfig readFluid(TableReader reader) {
  FluidConfig fluid;
  readKeys(reader, fluidKeys(), fluid);
  for (const TableReader& block : reader.tableArray("block"))
    fluid.blocks.push_back(readBlock(block));
  reader.finish();
  return fluid;
}

/// Run after every table was read, so that a misspelt table name is reported first.
void checkFluidLayout(const FluidConfig& fluid, const TableReader& reader) {
  if (fluid.layout == LayoutKind::Blocks && fluid.blocks.empty()) {
    reader.fail("layout", "layout \"blocks\" needs at least one [[fluid.block]] table");
  }
  if (fluid.layout != LayoutKind::Graded && fluid.layout != LayoutKind::HalfDiscPolar &&
      fluid.lattice_h_m > 0.0) {
    if (!isPowerOfTwo(fluid.lattice_h_m / fluid.h0_m)) {
      reader.fail("lattice_h_m",
                  "expected h0_m times a power of two (h0_m = " + shortNumber(fluid.h0_m) + ": " +
                      shortNumber(fluid.h0_m) + ", " + shortNumber(2.0 * fluid.h0_m) + ", " +
                      shortNumber(4.0 * fluid.h0_m) + ", ...), got " +
                      shortNumber(fluid.lattice_h_m));
    }
  }
}

/// A section read by its schema alone (CaseSchema.hpp).
template <class S>
S readSection(TableReader reader, const std::vector<Key<S>>& keys) {
  S section;
  readKeys(reader, keys, section);
  reader.finish();
  return section;
}

DomainConfig readDomain(TableReader reader) {
  DomainConfig domain;
  constexpr std::array<std::string_view, 4> kLimits{"x_min_m", "x_max_m", "y_min_m", "y_max_m"};
  const std::array<double*, 4> values{&domain.x_min_m, &domain.x_max_m, &domain.y_min_m,
                                      &domain.y_max_m};
  std::array<bool, 4> given{};
  for (std::size_t i = 0; i < kLimits.size(); ++i)
    given[i] = reader.read(kLimits[i], *values[i]);
  readNonNegative(reader, "margin_m", domain.margin_m);
  reader.finish();
  domain.given = given[0] || given[1] || given[2] || given[3];
  if (!domain.given) return domain;
  for (std::size_t i = 0; i < kLimits.size(); ++i) {
    if (!given[i]) {
      reader.fail(kLimits[i],
                  "missing: once one limit is given, all of x_min_m, x_max_m, "
                  "y_min_m, y_max_m are needed");
    }
  }
  reader.expect(domain.x_max_m > domain.x_min_m, "x_max_m", above("x_min_m", domain.x_min_m));
  reader.expect(domain.y_max_m > domain.y_min_m, "y_max_m", above("y_min_m", domain.y_min_m));
  return domain;
}

// ---- bodies and sensors ------------------------------------------------------------------------

/// A name usable as a CSV column: non-empty, without ','.
void readColumnName(TableReader& reader, std::string& name) {
  if (!reader.read("name", name)) return;
  const bool usable = !name.empty() && name.find(',') == std::string::npos;
  reader.expect(usable, "name", "a non-empty name without ',' (it names CSV columns)");
}

/// `path` relative to the directory of `case_file` (unless absolute), made absolute so that it
/// stays valid in the resolved case written elsewhere; empty stays empty.
std::string resolvePath(const std::string& path, const std::string& case_file) {
  if (path.empty()) return path;
  std::filesystem::path resolved(path);
  if (resolved.is_relative()) resolved = std::filesystem::path(case_file).parent_path() / resolved;
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(resolved, error);
  return (error ? resolved : absolute).lexically_normal().string();
}

/// Fails on `key` unless `path` (already resolved) names an existing regular file.
void expectFile(const TableReader& reader, std::string_view key, const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error)) return;
  reader.fail(key, "file not found: " + tomlQuoted(path) +
                       " (a relative path is relative to the case file's directory)");
}

HullConfig readHull(TableReader reader, const std::string& case_file) {
  HullConfig hull;
  reader.readEnum("shape", hull.shape, hullShapeKindFromString, hullShapeKindNames());
  readKeys(reader, wedgeKeys(), hull.wedge);
  readKeys(reader, cylinderKeys(), hull.cylinder);
  readKeys(reader, polygonKeys(), hull.polygon);
  reader.finish();
  hull.polygon.polygon_csv = resolvePath(hull.polygon.polygon_csv, case_file);
  if (hull.shape == HullShapeKind::Polygon) {
    if (hull.polygon.polygon_csv.empty()) {
      reader.fail("polygon_csv", "missing: shape \"polygon\" needs the path of its vertex CSV");
    }
    expectFile(reader, "polygon_csv", hull.polygon.polygon_csv);
  }
  return hull;
}

/// Each dof is a known name, listed once.
void checkDofs(const TableReader& reader, const std::vector<std::string>& dofs) {
  const std::vector<std::string> names = bodyDofNames();
  for (auto dof = dofs.begin(); dof != dofs.end(); ++dof) {
    if (std::find(names.begin(), names.end(), *dof) == names.end()) {
      reader.fail("dofs", "expected each of \"x\", \"y\", \"theta\", got " + tomlQuoted(*dof));
    }
    if (std::find(dofs.begin(), dof, *dof) != dof) {
      reader.fail("dofs", "degree of freedom " + tomlQuoted(*dof) + " is listed twice");
    }
  }
}

/// A free body needs a mass, and an inertia when it may rotate.
void checkFreeBody(const BodyConfig& body, const TableReader& reader) {
  if (body.mode != BodyMode::Free) return;
  const std::vector<coupling::BodyBackend> have = coupling::availableBodyBackends();
  if (std::find(have.begin(), have.end(), body.backend) == have.end()) {
    std::string message = "backend ";
    message += tomlQuoted(toString(body.backend));
    message += " is not in this build (built without DART): use \"newton_euler\"";
    reader.fail("backend", message);
  }
  if (body.dofs.empty()) {
    reader.fail("dofs", "mode \"free\" needs at least one of \"x\", \"y\", \"theta\"");
  }
  if (!(body.mass_kg_per_m > 0.0 || body.density_kgm3 > 0.0)) {
    reader.fail("mass_kg_per_m", "a free body needs mass_kg_per_m > 0 or density_kgm3 > 0");
  }
  const bool rotates = std::find(body.dofs.begin(), body.dofs.end(), "theta") != body.dofs.end();
  const bool inertia =
      body.inertia_kgm2_per_m > 0.0 || body.radius_of_gyration_m > 0.0 || body.density_kgm3 > 0.0;
  if (rotates && !inertia) {
    reader.fail("inertia_kgm2_per_m",
                "a free body with \"theta\" in dofs needs inertia_kgm2_per_m > 0, "
                "radius_of_gyration_m > 0 or density_kgm3 > 0");
  }
}

BodyConfig readBody(TableReader reader, std::size_t index, const std::string& case_file) {
  BodyConfig body;
  body.name = index == 0 ? "body" : "body" + std::to_string(index + 1);
  readColumnName(reader, body.name);
  reader.read("x_m", body.x_m);
  reader.read("y_m", body.y_m);
  reader.read("heel_deg", body.heel_deg);
  std::vector<double> cog;
  if (reader.read("cog_m", cog)) {
    reader.expect(cog.size() == 2, "cog_m", "an array of 2 numbers [x, y]");
    body.cog_given = true;
    body.cog_x_m = cog[0];
    body.cog_y_m = cog[1];
  }
  readNonNegative(reader, "mass_kg_per_m", body.mass_kg_per_m);
  readNonNegative(reader, "inertia_kgm2_per_m", body.inertia_kgm2_per_m);
  readNonNegative(reader, "radius_of_gyration_m", body.radius_of_gyration_m);
  readNonNegative(reader, "density_kgm3", body.density_kgm3);
  reader.readEnum("mode", body.mode, bodyModeFromString, bodyModeNames());
  if (reader.read("dofs", body.dofs)) checkDofs(reader, body.dofs);
  reader.readEnum("backend", body.backend, bodyBackendFromString, bodyBackendNames());
  reader.read("vx_ms", body.vx_ms);
  reader.read("vy_ms", body.vy_ms);
  reader.read("omega_degs", body.omega_degs);
  reader.read("velocity_csv", body.velocity_csv);
  reader.readEnum("velocity_csv_sign", body.velocity_csv_down_positive, velocityCsvSignFromString,
                  velocityCsvSignNames());
  const TableReader hull = reader.table("hull");
  reader.finish();
  body.hull = readHull(hull, case_file);
  checkFreeBody(body, reader);
  body.velocity_csv = resolvePath(body.velocity_csv, case_file);
  if (body.mode == BodyMode::Imposed && !body.velocity_csv.empty()) {
    expectFile(reader, "velocity_csv", body.velocity_csv);
  }
  return body;
}

SensorConfig readSensor(TableReader reader, std::size_t index) {
  SensorConfig sensor;
  sensor.name = "P" + std::to_string(index + 1);
  readColumnName(reader, sensor.name);
  reader.read("body", sensor.body);
  const bool has_z = reader.read("z_m", sensor.z_m);
  if (has_z) reader.expect(sensor.z_m >= 0.0, "z_m", "a number >= 0");
  const bool has_s = reader.read("s_m", sensor.s_m);
  if (has_s) reader.expect(sensor.s_m >= 0.0, "s_m", "a number >= 0");
  reader.readEnum("side", sensor.side, sensorSideFromString, sensorSideNames());
  readPositive(reader, "width_m", sensor.width_m);
  readPositive(reader, "k", sensor.k);
  reader.readEnum("method", sensor.method, sensorMethodFromString, sensorMethodNames());
  reader.finish();
  if (has_z && has_s) reader.fail("s_m", "give exactly one of z_m and s_m, not both");
  if (!has_z && !has_s) {
    reader.fail("z_m",
                "missing: give exactly one of z_m (height above the keel) and s_m "
                "(abscissa along the hull)");
  }
  return sensor;
}

RefinementZoneConfig readRefinementZone(TableReader reader) {
  const bool has_h = reader.has("h_m");
  RefinementZoneConfig zone;
  readKeys(reader, refinementKeys(), zone);
  reader.finish();
  if (!has_h) reader.fail("h_m", "missing: the zone's target smoothing length (a number > 0)");
  if (zone.zone == RefinementZoneKind::HullBand) {
    reader.expect(zone.band_m > 0.0, "band_m", "a number > 0 (the band's width) for a hull band");
  } else {
    reader.expect(zone.radius_m > 0.0, "radius_m", "a number > 0 (the disc's radius)");
  }
  return zone;
}

/// Each hull band names an existing body; an absent (or empty) body is the first body.
void resolveZoneBodies(std::vector<RefinementZoneConfig>& zones,
                       const std::vector<BodyConfig>& bodies,
                       const std::vector<TableReader>& readers) {
  for (std::size_t i = 0; i < zones.size(); ++i) {
    RefinementZoneConfig& zone = zones[i];
    if (zone.zone != RefinementZoneKind::HullBand) continue;
    if (bodies.empty())
      readers[i].fail("zone", "a hull band needs a [[body]], and the case has none");
    if (zone.body.empty()) zone.body = bodies.front().name;
    const bool known = std::any_of(bodies.begin(), bodies.end(),
                                   [&](const BodyConfig& body) { return body.name == zone.body; });
    if (!known) readers[i].fail("body", "unknown body " + tomlQuoted(zone.body));
  }
}

/// Fails on the first `[[TITLE]]` table whose name an earlier one already has.
template <class Config>
void checkUniqueNames(const std::vector<Config>& items, const std::vector<TableReader>& readers,
                      std::string_view title) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (items[j].name != items[i].name) continue;
      readers[i].fail("name", "duplicate name " + tomlQuoted(items[i].name) + " (also " +
                                  std::string(title) + "[" + std::to_string(j) + "])");
    }
  }
}

/// Each sensor names an existing body; an absent (or empty) body is the first body.
void resolveSensorBodies(std::vector<SensorConfig>& sensors, const std::vector<BodyConfig>& bodies,
                         const std::vector<TableReader>& readers) {
  std::string names;
  for (const BodyConfig& body : bodies)
    names += (names.empty() ? "" : ", ") + tomlQuoted(body.name);
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    SensorConfig& sensor = sensors[i];
    if (bodies.empty()) {
      readers[i].fail("body", "a [[sensor]] needs a [[body]], and the case has none");
    }
    if (sensor.body.empty()) sensor.body = bodies.front().name;
    const bool known = std::any_of(bodies.begin(), bodies.end(), [&](const BodyConfig& body) {
      return body.name == sensor.body;
    });
    if (!known) {
      readers[i].fail("body",
                      "unknown body " + tomlQuoted(sensor.body) + " (bodies: " + names + ")");
    }
  }
}

CaseConfig readCase(const toml::table& table, const CaseSources& sources) {
  TableReader root = TableReader::root(table, sources);
  CaseConfig config;
  readName(root, config.name);
  const TableReader fluid = root.table("fluid");
  config.fluid = readFluid(fluid);
  config.physics = readSection(root.table("physics"), physicsKeys());
  config.tank = readSection(root.table("tank"), tankKeys());
  config.domain = readDomain(root.table("domain"));
  config.time = readSection(root.table("time"), timeKeys());
  config.neighbours = readSection(root.table("neighbours"), neighbourKeys());
  config.loads = readSection(root.table("loads"), loadsKeys());
  const TableReader output = root.table("output");
  config.output = readSection(output, outputKeys());
  config.run = readSection(root.table("run"), runKeys());
  std::vector<TableReader> bodies = root.tableArray("body");
  for (std::size_t i = 0; i < bodies.size(); ++i)
    config.bodies.push_back(readBody(bodies[i], i, sources.file));
  const std::vector<TableReader> sensors = root.tableArray("sensor");
  for (std::size_t i = 0; i < sensors.size(); ++i)
    config.sensors.push_back(readSensor(sensors[i], i));
  const std::vector<TableReader> zones = root.tableArray("refinement");
  for (const TableReader& zone : zones)
    config.refinement.push_back(readRefinementZone(zone));
  root.finish();
  checkFluidLayout(config.fluid, fluid);
  checkUniqueNames(config.bodies, bodies, "body");
  checkUniqueNames(config.sensors, sensors, "sensor");
  resolveSensorBodies(config.sensors, config.bodies, sensors);
  resolveZoneBodies(config.refinement, config.bodies, zones);
  validateCaseGeometry(config, bodies, sensors, output);
  return config;
}

}  // namespace

CaseConfig parseCase(std::string_view toml_text, const std::string& source_name,
                     const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(source_name));
  } catch (const toml::parse_error& error) {
    const int line = static_cast<int>(error.source().begin.line);
    throw CaseError({source_name, line, "", "TOML syntax: " + std::string(error.description())});
  }
  const CaseSources sources{source_name, applyOverrides(root, overrides)};
  CaseConfig config = readCase(root, sources);
  config.source_path = source_name;
  return config;
}

CaseConfig loadCase(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw CaseError({path, 0, "",
                     "is a directory, not a case file (give the path of a .toml "
                     "case file, e.g. cases/zhao_wedge_imposed.toml)"});
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw CaseError({path, 0, "", "cannot open the case file"});
  std::ostringstream text;
  text << file.rdbuf();
  return parseCase(text.str(), path, overrides);
}

}  // namespace slamsph::app
