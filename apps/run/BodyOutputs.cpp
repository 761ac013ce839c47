#include "apps/run/BodyOutputs.hpp"

#include <cstdio>
#include <filesystem>

#include "fluid/HullPressureForce.hpp"
#include "fluid/HullSampling.hpp"

namespace slamsph::app {

namespace {
fluid::SensorParams sensorParams(const CaseConfig& cfg, const SensorConfig& s) {
  fluid::SensorParams p;
  p.width_m = s.width_m;
  p.k = s.k;
  p.h_m = cfg.fluid.h0_m;
  p.method = s.method == SensorMethodConfig::Kernel ? fluid::SensorMethod::Kernel
                                                    : fluid::SensorMethod::ParticleSampling;
  p.gravity_mps2 = cfg.physics.gravity ? cfg.physics.gravity_ms2 : 0.0;
  return p;
}

std::size_t bodyIndex(const CaseConfig& cfg, const std::string& name) {
  for (std::size_t k = 0; k < cfg.bodies.size(); ++k) {
    if (cfg.bodies[k].name == name) return k;
  }
  return 0;  // the loader has checked the name; empty means the first body
}

bodies::Pose2 poseOf(const coupling::CoupledBody& b) {
  return {b.state.x, b.state.y, b.state.theta};
}
}  // namespace

std::vector<PlacedSensor> buildSensors(const CaseConfig& cfg,
                                       const std::vector<coupling::CoupledBody>& bodies) {
  std::vector<PlacedSensor> out;
  for (const SensorConfig& s : cfg.sensors) {
    const std::size_t k = bodyIndex(cfg, s.body);
    const bodies::HullPolygon& hull = bodies[k].hull;
    const double abscissa = s.s_m >= 0.0 ? s.s_m : fluid::abscissaAtHeight(hull, s.z_m, s.side);
    out.push_back({s.name, k, fluid::PressureSensor(hull, abscissa, sensorParams(cfg, s))});
  }
  return out;
}

BodyOutputs::BodyOutputs(const CaseConfig& cfg, const std::string& out_dir,
                         const std::vector<coupling::CoupledBody>& bodies, CsvWriter::Mode mode)
    : cfg_(cfg), out_dir_(out_dir), sensors_(buildSensors(cfg, bodies)) {
  namespace fs = std::filesystem;
  if (!bodies.empty()) {
    // One body: plain column names; several: prefixed with the body name.
    const char* cols[] = {"x",  "y",  "theta", "vx",       "vy",       "omega",
                          "Fx", "Fy", "Mz",    "Fx_ghost", "Fy_ghost", "Mz_ghost"};
    std::vector<std::string> header{"t"};
    for (const auto& b : bodies) {
      for (const char* c : cols)
        header.push_back(bodies.size() == 1 ? c : b.name + "." + c);
    }
    bodies_csv_ =
        std::make_unique<CsvWriter>((fs::path(out_dir) / "bodies.csv").string(), header, mode);
  }
  if (!sensors_.empty()) {
    std::vector<std::string> header{"t"};
    for (const auto& s : sensors_)
      header.push_back(s.name);
    sensors_csv_ =
        std::make_unique<CsvWriter>((fs::path(out_dir) / "sensors.csv").string(), header, mode);
  }
}

void BodyOutputs::dropRowsAfter(double t) {
  if (bodies_csv_) bodies_csv_->dropRowsAfter(t);
  if (sensors_csv_) sensors_csv_->dropRowsAfter(t);
}

void BodyOutputs::write(double t, coupling::CoupledSystem& system) {
  if (bodies_csv_) {
    std::vector<double> row{t};
    for (std::size_t k = 0; k < system.bodies().size(); ++k) {
      const coupling::CoupledBody& b = system.bodies()[k];
      const fluid::HullLoad load = system.pressureLoad(k);
      const fluid::HullWrench ghost = system.fluid().ghostExchangeWrench(static_cast<int>(k));
      row.insert(row.end(),
                 {b.state.x, b.state.y, b.state.theta, b.state.vx, b.state.vy, b.state.omega,
                  load.fx, load.fy, load.mz, ghost.fx, ghost.fy, ghost.mz});
    }
    bodies_csv_->row(row);
  }
  if (sensors_csv_) {
    last_sensors_.assign(1, t);
    const fluid::ParticleSet& ps = system.fluid().particles();
    for (const PlacedSensor& s : sensors_) {
      const auto& b = system.bodies()[s.body];
      const auto rows =
          system.nearHull(s.body, fluid::sensorCandidateDistance(ps, s.sensor.params()));
      last_sensors_.push_back(s.sensor.read(ps, poseOf(b), rows).p);
    }
    sensors_csv_->row(last_sensors_);
    last_sensors_.erase(last_sensors_.begin());
  }
}

void BodyOutputs::writeProfiles(double t, coupling::CoupledSystem& system) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(out_dir_) / "profiles";
  fs::create_directories(dir);
  const fluid::ParticleSet& ps = system.fluid().particles();
  for (std::size_t k = 0; k < system.bodies().size(); ++k) {
    const coupling::CoupledBody& b = system.bodies()[k];
    fluid::SensorParams prm;
    prm.h_m = cfg_.fluid.h0_m;
    prm.gravity_mps2 = cfg_.physics.gravity ? cfg_.physics.gravity_ms2 : 0.0;
    std::vector<double> s(static_cast<std::size_t>(cfg_.output.profile_points));
    const double per = b.hull.perimeter();
    for (std::size_t i = 0; i < s.size(); ++i)
      s[i] = per * (i + 0.5) / s.size();
    const auto rows = system.nearHull(k, fluid::sensorCandidateDistance(ps, prm));
    const auto profile = fluid::pressureProfile(ps, b.hull, poseOf(b), prm, s, rows);
    char name[96];
    std::snprintf(name, sizeof name, "%s%s%.6f.csv",
                  system.bodies().size() == 1 ? "" : b.name.c_str(),
                  system.bodies().size() == 1 ? "" : "_", t);
    CsvWriter csv((dir / name).string(), {"s", "x", "z", "P", "wet"});
    for (const auto& p : profile)
      csv.row({p.s, p.x, p.y, p.p, p.wet ? 1.0 : 0.0});
  }
}

}  // namespace slamsph::app
