/// Hard cases stay stable: a flat impact, jets leaving the domain, a fall past the
/// knuckles, a long hydrostatic run on the graded layout, a body carried close to the tank
/// bottom and a cylinder sinking with refinement following it (cases/stability/*.toml, coarse
/// enough for CI). Each run must complete, stay finite,
/// keep its density in a band, keep every particle out of the hulls and inside the tank,
/// conserve mass and not gain energy. The checks read only the run's output (fields.h5,
/// bodies.csv, energy.csv, run.json) and rebuild the hulls from the case geometry.
#include <gtest/gtest.h>

#include "tests/common/CsvTable.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "apps/case/BodyGeometry.hpp"
#include "apps/case/CaseConfig.hpp"
#include "apps/case/CaseLoader.hpp"
#include "apps/io/FieldWriter.hpp"
#include "bodies/HullPolygon.hpp"
#include "bodies/Pose2.hpp"

namespace {

namespace fs = std::filesystem;
using slamsph::bodies::HullPolygon;
using slamsph::bodies::Pose2;
using slamsph::bodies::Vec2;

/// What a hard case is run with and the bounds its run must keep.
struct HardCase {
  std::string tag;                     ///< output folder under SLAMSPH_TEST_TMP
  std::string file;                    ///< case file under cases/stability/
  double rho_min_ratio = 0.0;          ///< lower bound of ρ/ρ0 over every snapshot
  double rho_max_ratio = 0.0;          ///< upper bound of ρ/ρ0 over every snapshot
  double hull_depth_tol_over_h = 0.0;  ///< allowed depth of a particle inside a hull [its h]
  double wall_tol_over_h0 = 0.0;       ///< allowed distance beyond a tank wall [h0]
  double energy_tol_j = 0.0;           ///< allowed energy gain, or excess over W(1 + tol) [J/m]
  double work_rel_tol = 0.0;           ///< imposed body: relative tolerance on W
};

/// A CSV table by column name.
using slamsph::test::readCsv;
using slamsph::test::Table;

/// What the checks measured, for the printout and the case-specific checks.
struct Figures {
  long particles = 0;
  long steps = 0;
  double wall_s = 0.0;
  double rho_min = 0.0, rho_max = 0.0;  ///< ρ/ρ0 extremes over every snapshot
  double max_hull_depth_over_h = 0.0;   ///< deepest particle inside a hull [h], 0 if none
  long particles_in_hull = 0;           ///< particles strictly inside a hull, all snapshots
  long particles_near_hull = 0;         ///< particles outside a hull within h of it, all snapshots
  double max_wall_excess_m = 0.0;       ///< farthest particle beyond a tank wall [m]
  double energy_change_j = 0.0;         ///< E(end) − E(0) [J/m] (fluid + free bodies)
  double max_energy_excess_j = 0.0;     ///< max over rows of E(t) − E(0) − allowed gain [J/m]
  double work_j = 0.0;                  ///< imposed bodies: W(end) done on the fluid [J/m]
  double work_ghost_j = 0.0;            ///< the same from the ghost-exchange load [J/m]
  double max_gain_over_work = 0.0;      ///< imposed bodies: max over rows of ΔE_fluid / W
  double mass_error_rel = 0.0;          ///< worst |mass + removed − mass0| / mass0
  long removed = 0;
  double removed_mass = 0.0;
  double wall_push_outs = 0.0;
  double hull_h_error = 0.0;          ///< run.json refinement_hull_h_error (refinement zones only)
  double splits = 0.0, merges = 0.0;  ///< run.json refinement_splits, refinement_merges
  Table bodies;                       ///< bodies.csv (empty without bodies)
  slamsph::app::CaseConfig cfg;
};

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Value text of top-level key `key` in the flat JSON object `json` ("" when absent).
std::string jsonValue(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const std::size_t at = json.find(tag);
  if (at == std::string::npos) return "";
  const std::size_t from = at + tag.size();
  if (json[from] == '"') return json.substr(from + 1, json.find('"', from + 1) - from - 1);
  return json.substr(from, json.find_first_of(",\n}", from) - from);
}

double jsonNumber(const std::string& json, const std::string& key) {
  const std::string v = jsonValue(json, key);
  return v.empty() || v == "null" ? std::numeric_limits<double>::quiet_NaN() : std::stod(v);
}

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

/// The hull of a body in its body frame (origin at G), built from the case geometry as the
/// solver builds it (apps/case/BodyGeometry).
HullPolygon hullAboutG(const slamsph::app::BodyConfig& b) {
  const HullPolygon shape = slamsph::app::hullInShapeFrame(b);
  return shape.translated(-slamsph::app::centreOfGravity(b, shape));
}

/// Index of the bodies.csv row at time t (rows and snapshots are written at the same step).
std::size_t rowAt(const std::vector<double>& times, double t) {
  const auto it = std::lower_bound(times.begin(), times.end(), t - 1e-12);
  EXPECT_TRUE(it != times.end() && std::abs(*it - t) <= 1e-12 * std::max(1.0, t))
      << "no bodies.csv row at t = " << t;
  return it == times.end() ? times.size() - 1 : static_cast<std::size_t>(it - times.begin());
}

/// Column `name` of body k of bodies.csv (plain names for one body, "name.col" for several).
const std::vector<double>& column(const Figures& f, std::size_t k, const std::string& name) {
  const std::string key = f.cfg.bodies.size() == 1 ? name : f.cfg.bodies[k].name + "." + name;
  return f.bodies.at(key);
}

/// Extra `--set` options from SLAMSPH_HARD_CASES_SET (empty when unset, as in CI): the same
/// checks then judge another integrator or time step (docs/performance.md, "The integrators").
std::string extraSettings() {
  const char* extra = std::getenv("SLAMSPH_HARD_CASES_SET");
  return extra != nullptr ? std::string(" ") + extra : std::string();
}

/// Runs `c` with two threads and checks it; returns the figures it measured.
Figures runAndCheck(const HardCase& c) {
  Figures f;
  const std::string out = std::string(SLAMSPH_TEST_TMP) + "/stability_" + c.tag;
  const std::string cmd = std::string(SLAMSPH_BIN) + " run " + SLAMSPH_SOURCE_DIR +
                          "/cases/stability/" + c.file + " --quiet --threads 2 --out " + out +
                          extraSettings();
  // Threads that spin at OpenMP barriers make a two-thread run 5-6x slower whenever another
  // process holds one of the two cores (ctest -j2, a shared CI runner): measured 0.26-0.34e6
  // against 1.6-1.7e6 particle force evaluations/s with passive waiting. A caller's choice wins.
  setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
  fs::remove_all(out);
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  f.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // The run completed, exit 0.
  const std::string json = readText(out + "/run.json");
  EXPECT_EQ(rc, 0) << cmd << "\nrun.json message: " << jsonValue(json, "message");
  EXPECT_EQ(jsonValue(json, "status"), "completed") << jsonValue(json, "message");
  f.particles = std::lround(jsonNumber(json, "particles"));
  f.steps = std::lround(jsonNumber(json, "steps"));
  f.removed = std::lround(jsonNumber(json, "particles_removed"));
  f.removed_mass = jsonNumber(json, "particles_removed_mass_kg");
  f.wall_push_outs = jsonNumber(json, "wall_push_outs");
  f.hull_h_error = jsonNumber(json, "refinement_hull_h_error");
  f.splits = jsonNumber(json, "refinement_splits");
  f.merges = jsonNumber(json, "refinement_merges");
  EXPECT_TRUE(std::isfinite(f.removed_mass));
  if (!fs::exists(out + "/case.toml") || !fs::exists(out + "/fields.h5")) {
    ADD_FAILURE() << "no output in " << out;
    return f;
  }

  f.cfg = slamsph::app::loadCase(out + "/case.toml", {});
  const slamsph::app::CaseConfig& cfg = f.cfg;
  const double rho0 = cfg.fluid.rho0_kgm3;
  const double g = cfg.physics.gravity ? cfg.physics.gravity_ms2 : 0.0;
  if (!cfg.bodies.empty()) f.bodies = readCsv(out + "/bodies.csv");
  for (const auto& [name, col] : f.bodies)
    EXPECT_TRUE(allFinite(col)) << "bodies.csv column " << name << " is not finite";
  std::vector<HullPolygon> hulls;
  for (const auto& b : cfg.bodies)
    hulls.push_back(hullAboutG(b));

  // Every snapshot: finite, density band, out of every hull, inside the tank.
  const std::string h5 = out + "/fields.h5";
  const std::vector<std::string> snaps = slamsph::app::listSnapshots(h5);
  EXPECT_GE(snaps.size(), 2u);
  std::vector<double> snap_mass;
  f.rho_min = std::numeric_limits<double>::infinity();
  f.rho_max = -f.rho_min;
  for (const std::string& s : snaps) {
    const double t = slamsph::app::snapshotTime(h5, s);
    std::map<std::string, std::vector<double>> d;
    for (const char* name : {"x", "y", "vx", "vy", "rho", "p", "h", "mass"}) {
      d[name] = slamsph::app::readDoubleDataset(h5, s, name);
      EXPECT_TRUE(allFinite(d[name])) << s << "/" << name << " is not finite";
    }
    const auto &x = d["x"], &y = d["y"], &rho = d["rho"], &h = d["h"], &m = d["mass"];
    double mass = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      mass += m[i];
      f.rho_min = std::min(f.rho_min, rho[i] / rho0);
      f.rho_max = std::max(f.rho_max, rho[i] / rho0);
      double excess = 0.0;  // distance beyond the nearest tank wall
      if (cfg.tank.shape == slamsph::app::TankShape::Rectangle) {
        excess = std::max({-y[i], y[i] < cfg.tank.height_m ? -x[i] : 0.0,
                           y[i] < cfg.tank.height_m ? x[i] - cfg.tank.width_m : 0.0});
      } else if (cfg.tank.shape == slamsph::app::TankShape::HalfDisc) {
        excess = y[i] < 0.0 ? std::hypot(x[i], y[i]) - cfg.tank.radius_m
                            : std::abs(x[i]) - cfg.tank.radius_m;
      }
      f.max_wall_excess_m = std::max(f.max_wall_excess_m, excess);
    }
    snap_mass.push_back(mass);
    for (std::size_t k = 0; k < hulls.size(); ++k) {
      const std::size_t r = rowAt(f.bodies.at("t"), t);
      const Pose2 pose{column(f, k, "x")[r], column(f, k, "y")[r], column(f, k, "theta")[r]};
      const HullPolygon& hull = hulls[k];
      for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec2 p = pose.toBody({x[i], y[i]});
        if (p.x < hull.boxMin().x - h[i] || p.x > hull.boxMax().x + h[i] ||
            p.y < hull.boxMin().y - h[i] || p.y > hull.boxMax().y + h[i])
          continue;
        if (!hull.contains(p)) {
          if (hull.closestPoint(p).signed_distance < h[i]) ++f.particles_near_hull;
          continue;
        }
        ++f.particles_in_hull;
        const double depth = -hull.closestPoint(p).signed_distance / h[i];
        f.max_hull_depth_over_h = std::max(f.max_hull_depth_over_h, depth);
      }
    }
  }
  EXPECT_GE(f.rho_min, c.rho_min_ratio) << "density below the band";
  EXPECT_LE(f.rho_max, c.rho_max_ratio) << "density above the band";
  EXPECT_LE(f.max_hull_depth_over_h, c.hull_depth_tol_over_h)
      << f.particles_in_hull << " particle(s) inside a hull over all snapshots";
  // The check itself: a wetted hull has particles within h of it, so its pose was found.
  if (!hulls.empty()) {
    EXPECT_GT(f.particles_near_hull, 0) << "no particle near any hull";
  }
  EXPECT_LE(f.max_wall_excess_m, c.wall_tol_over_h0 * cfg.fluid.h0_m)
      << "a particle lies behind a tank wall";

  // Mass: energy.csv at every row (= fields.h5 sum), plus the mass removed, is the initial mass.
  const Table energy = readCsv(out + "/energy.csv");
  for (const auto& [name, col] : energy)
    EXPECT_TRUE(allFinite(col)) << "energy.csv column " << name << " is not finite";
  const std::vector<double>& e_t = energy.at("t");
  const std::vector<double>& e_mass = energy.at("mass_kg");
  EXPECT_EQ(e_t.size(), snaps.size());
  const double mass0 = e_mass.front();
  for (std::size_t k = 0; k < e_mass.size() && k < snap_mass.size(); ++k) {
    EXPECT_NEAR(e_mass[k], snap_mass[k], 1e-12 * mass0) << "energy.csv row " << k;
    EXPECT_LE(e_mass[k], mass0 * (1.0 + 1e-12)) << "mass grew at row " << k;  // only removal
  }
  f.mass_error_rel = std::abs(e_mass.back() + f.removed_mass - mass0) / mass0;
  EXPECT_LE(f.mass_error_rel, 1e-12) << "mass + removed mass != initial mass";  // round-off
  if (f.removed == 0) {
    EXPECT_EQ(f.removed_mass, 0.0);
  }

  // Energy: fluid (energy.csv) plus free bodies (½mv² + ½Iω² + m g y_G); an imposed body's
  // work W(t) = −∫(Fx vx + Fy vy + Mz ω) dt on the fluid (trapezoid over bodies.csv rows).
  std::vector<double> work_at_row;  // W at each bodies.csv row
  std::vector<double> ghost_work_at_row;
  std::vector<double> body_energy(e_t.size(), 0.0);
  bool imposed = false;
  if (!cfg.bodies.empty()) {
    const std::vector<double>& bt = f.bodies.at("t");
    work_at_row.assign(bt.size(), 0.0);
    ghost_work_at_row.assign(bt.size(), 0.0);
    for (std::size_t k = 0; k < cfg.bodies.size(); ++k) {
      const auto& b = cfg.bodies[k];
      const auto &vx = column(f, k, "vx"), &vy = column(f, k, "vy"), &om = column(f, k, "omega");
      if (b.mode == slamsph::app::BodyMode::Imposed) {
        imposed = true;
        auto work = [&](const char* fx_col, const char* fy_col, const char* mz_col,
                        std::vector<double>& at_row) {
          const auto &fx = column(f, k, fx_col), &fy = column(f, k, fy_col);
          const auto& mz = column(f, k, mz_col);
          double w = 0.0;
          for (std::size_t r = 1; r < bt.size(); ++r) {
            const double p0 = fx[r - 1] * vx[r - 1] + fy[r - 1] * vy[r - 1] + mz[r - 1] * om[r - 1];
            const double p1 = fx[r] * vx[r] + fy[r] * vy[r] + mz[r] * om[r];
            w -= 0.5 * (p0 + p1) * (bt[r] - bt[r - 1]);
            at_row[r] += w;
          }
        };
        work("Fx", "Fy", "Mz", work_at_row);
        work("Fx_ghost", "Fy_ghost", "Mz_ghost", ghost_work_at_row);
      } else if (b.mode == slamsph::app::BodyMode::Free) {
        EXPECT_GT(b.mass_kg_per_m, 0.0) << "the checks need the mass in the case";
        const double inertia =
            b.inertia_kgm2_per_m > 0.0
                ? b.inertia_kgm2_per_m
                : b.mass_kg_per_m * b.radius_of_gyration_m * b.radius_of_gyration_m;
        const auto& yg = column(f, k, "y");
        for (std::size_t row = 0; row < e_t.size(); ++row) {
          const std::size_t r = rowAt(bt, e_t[row]);
          body_energy[row] += 0.5 * b.mass_kg_per_m * (vx[r] * vx[r] + vy[r] * vy[r]) +
                              0.5 * inertia * om[r] * om[r] + b.mass_kg_per_m * g * yg[r];
        }
      }
    }
  }
  const std::vector<double>& e_fluid = energy.at("total_J");
  const double e0 = e_fluid.front() + body_energy.front();
  f.max_energy_excess_j = -std::numeric_limits<double>::infinity();
  for (std::size_t row = 0; row < e_t.size(); ++row) {
    const double change = e_fluid[row] + body_energy[row] - e0;
    double allowed = 0.0;
    if (imposed) {
      const std::size_t r = rowAt(f.bodies.at("t"), e_t[row]);
      const double w = work_at_row[r];
      allowed = w * (1.0 + (w > 0.0 ? c.work_rel_tol : -c.work_rel_tol));
      if (w > 0.0) f.max_gain_over_work = std::max(f.max_gain_over_work, change / w);
      if (row + 1 == e_t.size()) {
        f.work_j = w;
        f.work_ghost_j = ghost_work_at_row[r];
      }
    }
    f.max_energy_excess_j = std::max(f.max_energy_excess_j, change - allowed);
    if (row + 1 == e_t.size()) f.energy_change_j = change;
  }
  EXPECT_LE(f.max_energy_excess_j, c.energy_tol_j) << "the energy grew";

  std::printf(
      "[%s] particles %ld, steps %ld, wall %.1f s, rho/rho0 in [%.4f, %.4f], energy change "
      "%.4g J/m (W %.4g J/m, from the ghost load %.4g J/m, max dE/W %.3f, max excess %.3g J/m), "
      "mass error %.2g, removed %ld (%.4g kg/m), wall_push_outs %.0f, inside hulls %ld (deepest "
      "%.3f h), near hulls %ld, beyond walls %.3g m\n",
      c.tag.c_str(), f.particles, f.steps, f.wall_s, f.rho_min, f.rho_max, f.energy_change_j,
      f.work_j, f.work_ghost_j, f.max_gain_over_work, f.max_energy_excess_j, f.mass_error_rel,
      f.removed, f.removed_mass, f.wall_push_outs, f.particles_in_hull, f.max_hull_depth_over_h,
      f.particles_near_hull, f.max_wall_excess_m);
  std::fflush(stdout);
  auto record = [](const char* key, double v) {
    ::testing::Test::RecordProperty(key, std::to_string(v));
  };
  record("particles", static_cast<double>(f.particles));
  record("steps", static_cast<double>(f.steps));
  record("wall_s", f.wall_s);
  record("rho_min_ratio", f.rho_min);
  record("rho_max_ratio", f.rho_max);
  record("energy_change_j", f.energy_change_j);
  record("work_j", f.work_j);
  record("particles_removed", static_cast<double>(f.removed));
  record("wall_push_outs", f.wall_push_outs);
  return f;
}

}  // namespace

// Tolerances shared by the cases below.
// No particle deeper than 0.05 h inside a hull: push-out runs before each evaluation, so a
// snapshot may catch one that moved in since, by at most v·dt = K·h·v/c0 < 0.05 h (K = 0.23).
constexpr double kHullDepthTolOverH = 0.05;
// No particle more than 0.1 h0 behind a tank wall: one pressed onto a wall (the keel-bottom film)
// may sit a round-off distance behind it; a particle at rest keeps half a spacing (0.4 h0) off it.
constexpr double kWallTolOverH0 = 0.1;

TEST(HardCases, FlatImpact10DegAt10ms) {
  HardCase c;
  c.tag = "flat_impact";
  c.file = "flat_impact_10deg.toml";
  // Wagner's 4 MPa at the spray roots is ρ/ρ0 = 1.12 at c0 = 150 m/s: 1.3 leaves room for the
  // coarse overshoot there (1.19 measured); the spray shed at the knuckles is in tension
  // (p0 = 0): 0.8 flags a runaway tensile instability, not the 0.88 measured.
  c.rho_min_ratio = 0.8;
  c.rho_max_ratio = 1.3;
  c.hull_depth_tol_over_h = kHullDepthTolOverH;
  c.wall_tol_over_h0 = kWallTolOverH0;
  // W is integrated from the sampled hull pressure load (41)-(42), which lags the ghost load the
  // fluid feels in the first wetted instants: ΔE = 1.03 W at 0.5 ms (W_ghost = 1.24 W there),
  // 0.78 W at the end. 5 % covers that lag; 1 J/m (1e-4 of W) the first rows, where W ≈ 0.
  c.work_rel_tol = 0.05;
  c.energy_tol_j = 1.0;
  runAndCheck(c);
}

TEST(HardCases, Wedge30JetsLeaveTheDomain) {
  HardCase c;
  c.tag = "jets";
  c.file = "wedge30_jets_leave_domain.toml";
  // The first contact's acoustic pressure ρ c0 V = 0.49 MPa is ρ/ρ0 = 1.07 (1.09 measured):
  // 1.2 leaves room for coarse noise; jets and separated sheets in tension: 0.85 (0.96 measured).
  c.rho_min_ratio = 0.85;
  c.rho_max_ratio = 1.2;
  c.hull_depth_tol_over_h = kHullDepthTolOverH;
  c.wall_tol_over_h0 = kWallTolOverH0;
  c.work_rel_tol = 0.05;  // as for the flat impact: the pressure load lags the ghost load
  c.energy_tol_j = 1.0;   // 2e-4 of W: the first rows, where W ≈ 0
  const Figures f = runAndCheck(c);
  EXPECT_GT(f.removed, 0) << "no jet particle left the domain";
}

TEST(HardCases, DropPastTheKnuckles) {
  HardCase c;
  c.tag = "past_knuckles";
  c.file = "zhao_drop_past_knuckles.toml";
  // As for the constant-velocity entry (the body slows from 6.15 m/s): 0.93-1.06 measured.
  c.rho_min_ratio = 0.85;
  c.rho_max_ratio = 1.2;
  c.hull_depth_tol_over_h = kHullDepthTolOverH;
  c.wall_tol_over_h0 = kWallTolOverH0;
  // 1e-3 of the 4.56 kJ/m entry kinetic energy: DART advances the body with the sampled pressure
  // load while the fluid feels the ghost load; their mismatch added 0.12 J/m (3e-5).
  c.energy_tol_j = 5.0;
  const Figures f = runAndCheck(c);
  const HullPolygon hull = hullAboutG(f.cfg.bodies[0]);
  const double keel = column(f, 0, "y").back() + hull.boxMin().y;  // unheeled, 1 DOF
  std::printf("[past_knuckles] keel %.4f m below the still water at the end\n", -keel);
  ::testing::Test::RecordProperty("keel_depth_m", std::to_string(-keel));
  EXPECT_LT(keel, -0.18) << "the keel did not get past the knuckles (0.144 m above it)";
}

TEST(HardCases, HydrostaticGradedFiveSeconds) {
  HardCase c;
  c.tag = "hydrostatic";
  c.file = "hydrostatic_graded_5s.toml";
  // The hydrostatic profile spans ρ/ρ0 = 1 to 1.009 (ρ0 g R at the bottom); the relaxation of
  // the layout may move it by 1 %.
  c.rho_min_ratio = 0.99;
  c.rho_max_ratio = 1.02;
  c.wall_tol_over_h0 = kWallTolOverH0;
  // Nothing feeds a fluid at rest: 0.01 J/m (7e-6 of |E_potential| = 1.4 kJ/m) is the RK3
  // round-off over 28 000 steps; viscosity and δ-SPH only take energy out.
  c.energy_tol_j = 0.01;
  const Figures f = runAndCheck(c);
  // A particle leaving a fluid at rest has gone through the basin wall. (Removing one below
  // y = 0 raises E, its potential energy being negative: the energy check alone would miss it.)
  EXPECT_EQ(f.removed, 0) << "particles fell out of the basin";
}

TEST(HardCases, LightWedgeNearTheTankBottom) {
  HardCase c;
  c.tag = "near_bottom";
  c.file = "light_wedge_shallow_tank.toml";
  // A 1.4 m/s entry and a squeezed film: ρ/ρ0 within 0.97-1.07 measured.
  c.rho_min_ratio = 0.85;
  c.rho_max_ratio = 1.2;
  c.hull_depth_tol_over_h = kHullDepthTolOverH;
  c.wall_tol_over_h0 = kWallTolOverH0;
  // 4 % of the 24.6 J/m entry kinetic energy: the sampled pressure load already pulls the hull
  // down (~25 N/m) while its keel is still 2 h0 above the water, with no reaction on the fluid
  // (0.32 J/m gained before contact).
  c.energy_tol_j = 1.0;
  const Figures f = runAndCheck(c);
  const HullPolygon hull = hullAboutG(f.cfg.bodies[0]);
  const auto& yg = column(f, 0, "y");
  const double clearance = *std::min_element(yg.begin(), yg.end()) + hull.boxMin().y;
  std::printf("[near_bottom] smallest keel clearance %.4f m = %.2f h0\n", clearance,
              clearance / f.cfg.fluid.h0_m);
  ::testing::Test::RecordProperty("min_keel_clearance_m", std::to_string(clearance));
  EXPECT_GT(clearance, 0.0) << "the keel went through the bottom";
  EXPECT_LT(clearance, 6.0 * f.cfg.fluid.h0_m) << "the keel did not get within a few h0";
}

TEST(HardCases, CylinderSinksWithTheRefinementFollowingIt) {
  HardCase c;
  c.tag = "cylinder_sinking";
  c.file = "cylinder_sinking_refined.toml";
  // A slow flow (≲ 0.6 m/s at c0 = 20 m/s): ρ/ρ0 within 0.996-1.018 measured.
  c.rho_min_ratio = 0.95;
  c.rho_max_ratio = 1.06;
  c.hull_depth_tol_over_h = kHullDepthTolOverH;
  c.wall_tol_over_h0 = kWallTolOverH0;
  // The sinking releases 5.4 J/m of potential energy, which viscosity and δ-SPH dissipate
  // (-5.0 J/m at the end, no excess measured); a split adds its strain share of kinetic energy,
  // of order (Δx/4·|∇v|/|v|)² of the local flow's: 0.05 J/m is far above it.
  c.energy_tol_j = 0.05;
  const Figures f = runAndCheck(c);
  // It travels: G at least three diameters below where it started.
  const auto& yg = column(f, 0, "y");
  EXPECT_LT(yg.back(), yg.front() - 3.0 * 0.1) << "the cylinder did not sink three diameters";
  // The resolution follows it: the fluid within 2 h0 of the hull has h within 5 % of h0 at
  // every pass, as the issue asks (a coarse particle left beside the hull would be at 2-8 h0).
  EXPECT_LE(f.hull_h_error, 0.05);
  EXPECT_GT(f.splits, 500.0);  // splits ahead of the body, merges in its wake
  EXPECT_GT(f.merges, 500.0);
  std::printf("cylinder: sank %.3f m, hull h error %.4f, %.0f splits, %.0f merges\n",
              yg.front() - yg.back(), f.hull_h_error, f.splits, f.merges);
}
