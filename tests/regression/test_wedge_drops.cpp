/// Free wedge drops coupled through DART, at CI resolution.
#include <gtest/gtest.h>

#include "tests/common/CsvTable.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "apps/case/BodyGeometry.hpp"
#include "apps/case/CaseLoader.hpp"
#include "apps/run/Simulation.hpp"

using namespace slamsph;

namespace {
using slamsph::test::readCsv;
using slamsph::test::Table;

Table runDrop(const std::string& case_file, const std::string& tag,
              std::vector<std::string> overrides) {
  const std::string out = std::string(SLAMSPH_TEST_TMP) + "/drop_" + tag;
  std::filesystem::remove_all(out);
  auto cfg = app::loadCase(std::string(SLAMSPH_SOURCE_DIR) + "/cases/" + case_file, overrides);
  app::Simulation sim(cfg);
  EXPECT_EQ(sim.run({out, 0, true}), app::RunOutcome::Completed);
  return readCsv(out + "/bodies.csv");
}

// First contact: the keel (G minus its height above the keel, θ = 0) reaches y = 0.
double contactTime(const Table& b, double offset) {
  for (std::size_t k = 1; k < b.at("t").size(); ++k) {
    const double y0 = b.at("y")[k - 1] - offset, y1 = b.at("y")[k] - offset;
    if (y0 > 0.0 && y1 <= 0.0) {
      return b.at("t")[k - 1] + (b.at("t")[k] - b.at("t")[k - 1]) * y0 / (y0 - y1);
    }
  }
  return NAN;
}

double interp(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  for (std::size_t k = 1; k < x.size(); ++k) {
    if (xq <= x[k]) return y[k - 1] + (y[k] - y[k - 1]) * (xq - x[k - 1]) / (x[k] - x[k - 1]);
  }
  return y.back();
}
}  // namespace

// Momentum theory: (M + m_a) dV/dt = M g − C ρ h V², m_a = C ρ h²/2, C = 13.8 (similarity).
TEST(WedgeDrop, OneDofFollowsMomentumTheoryUntilTheKnucklesWet) {
  const double M = 241.0, g = 9.81, rho = 1000.0, C = 13.8;
  const std::vector<std::string> set = {"fluid.h0_m=0.006", "time.end_s=0.6425",
                                        "output.fields_every_s=0", "output.bodies_every_s=0.0002"};
  const auto b = runDrop("zhao_wedge_drop_1dof.toml", "1dof", set);
  const auto cfg =
      app::loadCase(std::string(SLAMSPH_SOURCE_DIR) + "/cases/zhao_wedge_drop_1dof.toml", set);
  const double g_above_keel =
      app::centreOfGravity(cfg.bodies[0], app::hullInShapeFrame(cfg.bodies[0])).y;
  const double tc = contactTime(b, g_above_keel);
  ASSERT_TRUE(std::isfinite(tc));
  // RK4 of the model from contact, V0 = the SPH body's speed at contact.
  double V = -interp(b.at("t"), b.at("vy"), tc), h = 0.0, t = 0.0, worst = 0.0;
  const double dt = 1e-5;
  auto rate = [&](double Vv, double hh) {
    return (M * g - C * rho * hh * Vv * Vv) / (M + 0.5 * C * rho * hh * hh);
  };
  while (t < 0.015 - 1e-12) {
    const double k1 = rate(V, h), l1 = V;
    const double k2 = rate(V + 0.5 * dt * k1, h + 0.5 * dt * l1), l2 = V + 0.5 * dt * k1;
    const double k3 = rate(V + 0.5 * dt * k2, h + 0.5 * dt * l2), l3 = V + 0.5 * dt * k2;
    const double k4 = rate(V + dt * k3, h + dt * l3), l4 = V + dt * k3;
    V += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    h += dt / 6 * (l1 + 2 * l2 + 2 * l3 + l4);
    t += dt;
    const double v_sph = -interp(b.at("t"), b.at("vy"), tc + t);
    worst = std::max(worst, std::abs(v_sph / V - 1.0));
  }
  std::printf("contact at %.5f s; worst |V_sph/V_model - 1| over 15 ms: %.4f (V_model %.3f)\n", tc,
              worst, V);
  EXPECT_LT(worst, 0.02);  // the 2% bound until the knuckles wet (~15 ms)
}

TEST(WedgeDrop, SymmetricThreeDofDropStaysSymmetricAndMatchesOneDof) {
  const std::vector<std::string> common = {"fluid.h0_m=0.008", "time.end_s=0.6375",
                                           "output.fields_every_s=0",
                                           "output.bodies_every_s=0.0002"};
  const auto one = runDrop("zhao_wedge_drop_1dof.toml", "sym1", common);
  // The same section free in x, y and θ, without heel. The case file is the 1-DOF one; the
  // degrees of freedom of a body table cannot be --set, so the 3-DOF case is written here.
  const std::string src = std::string(SLAMSPH_SOURCE_DIR) + "/cases/zhao_wedge_drop_1dof.toml";
  std::ifstream in(src);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find("dofs = [\"y\"]"), 12, "dofs = [\"x\", \"y\", \"theta\"]");
  const std::string out = std::string(SLAMSPH_TEST_TMP) + "/drop_sym3";
  std::filesystem::remove_all(out);
  auto cfg = app::parseCase(s, src, common);
  app::Simulation sim(cfg);
  ASSERT_EQ(sim.run({out, 0, true}), app::RunOutcome::Completed);
  const auto three = readCsv(out + "/bodies.csv");
  const double M = 241.0, I = M * 0.1 * 0.1, g = 9.81, b = 0.25;
  double worst_lat = 0.0, worst_v = 0.0, peak_ay = 0.0;
  for (std::size_t k = 0; k < three.at("t").size(); ++k) {
    const double ay = std::abs(three.at("Fy")[k] / M - g);
    peak_ay = std::max(peak_ay, std::abs(three.at("Fy")[k] / M));
    worst_lat =
        std::max({worst_lat, std::abs(three.at("Fx")[k]) / M, std::abs(three.at("Mz")[k]) / I * b});
    (void)ay;
    const double v1 = interp(one.at("t"), one.at("vy"), three.at("t")[k]);
    worst_v = std::max(worst_v, std::abs(three.at("vy")[k] / v1 - 1.0));
  }
  std::printf(
      "peak hydrodynamic acceleration %.2f m/s^2; worst lateral %.4f; worst vy ratio %.5f\n",
      peak_ay, worst_lat, worst_v);
  EXPECT_LT(worst_lat, 0.01 * peak_ay);  // the 1% (α scaled by the half-breadth)
  EXPECT_LT(worst_v, 0.01);              // vertical motion as in 1 DOF, within 1%
}

TEST(WedgeDrop, OppositeHeelsGiveMirroredMotions) {
  const std::vector<std::string> common = {"fluid.h0_m=0.008", "time.end_s=0.362",
                                           "output.fields_every_s=0",
                                           "output.bodies_every_s=0.0005"};
  const std::string src = std::string(SLAMSPH_SOURCE_DIR) + "/cases/wedge20_heeled_drop_3dof.toml";
  std::ifstream in(src);
  std::stringstream text;
  text << in.rdbuf();
  const std::string base = text.str();
  std::map<int, Table> runs;
  for (int heel : {10, -10}) {
    std::string s = base;
    s.replace(s.find("heel_deg = 10.0"), 15, "heel_deg = " + std::to_string(heel) + ".0");
    const std::string out = std::string(SLAMSPH_TEST_TMP) + "/drop_heel" + std::to_string(heel);
    std::filesystem::remove_all(out);
    app::Simulation sim(app::parseCase(s, src, common));
    ASSERT_EQ(sim.run({out, 0, true}), app::RunOutcome::Completed);
    runs[heel] = readCsv(out + "/bodies.csv");
  }
  const Table& p = runs[10];
  const Table& m = runs[-10];
  ASSERT_EQ(p.at("t").size(), m.at("t").size());
  double scale_x = 0.0, scale_th = 0.0, err_x = 0.0, err_th = 0.0;
  for (std::size_t k = 0; k < p.at("t").size(); ++k) {
    scale_x = std::max(scale_x, std::abs(p.at("x")[k]));
    scale_th = std::max(scale_th, std::abs(p.at("theta")[k]));
    err_x = std::max(err_x, std::abs(p.at("x")[k] + m.at("x")[k]));
    err_th = std::max(err_th, std::abs(p.at("theta")[k] + m.at("theta")[k]));
  }
  std::printf("mirror errors: x %.3g of %.3g m, theta %.3g of %.3g rad\n", err_x, scale_x, err_th,
              scale_th);
  EXPECT_LT(err_x, 0.02 * scale_x);  // the 2%
  EXPECT_LT(err_th, 0.02 * scale_th);
}
