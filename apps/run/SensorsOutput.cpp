#include "apps/run/SensorsOutput.hpp"

#include <filesystem>

#include "apps/run/BodiesOutput.hpp"
#include "fluid/HullSampling.hpp"

namespace slamsph::app {

namespace {
constexpr const char* kNext = "next_sensor_s";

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

std::vector<std::string> header(const std::vector<PlacedSensor>& sensors) {
  std::vector<std::string> out{"t"};
  for (const auto& s : sensors)
    out.push_back(s.name);
  return out;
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

SensorsOutput::SensorsOutput(const std::string& out_dir, bool resume, double every_s,
                             std::vector<PlacedSensor> sensors)
    : sensors_(std::move(sensors)),
      csv_((std::filesystem::path(out_dir) / "sensors.csv").string(), header(sensors_),
           resume ? CsvWriter::Mode::Append : CsvWriter::Mode::Truncate),
      every_s_(every_s) {}

void SensorsOutput::start(RunContext& c) {
  c.clk.entry(kNext) = c.clk.t;
  afterStep(c);
}

void SensorsOutput::resume(RunContext& c) {
  c.clk.entry(kNext) = c.clk.scheduled(kNext, "next_body_s");  // older checkpoints
  csv_.dropRowsAfter(c.clk.t);
}

void SensorsOutput::afterStep(RunContext& c) {
  if (!dueEvery(c.clk, kNext, every_s_)) return;
  row_.assign(1, c.clk.t);
  const fluid::ParticleSet& ps = c.system.fluid().particles();
  for (const PlacedSensor& s : sensors_) {
    const coupling::BodyState& st = c.system.bodies()[s.body].state;
    const auto rows =
        c.system.nearHull(s.body, fluid::sensorCandidateDistance(ps, s.sensor.params()));
    row_.push_back(s.sensor.read(ps, st.pose(), rows).p);
  }
  csv_.row(row_);
}

}  // namespace slamsph::app
