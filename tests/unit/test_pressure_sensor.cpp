/// @file test_pressure_sensor.cpp
/// Virtual pressure sensor (Oger et al. 2006 §3, eqs. (32)-(36)) and pressure-force integration
/// ((41)-(42)) against analytic pressure fields on particle lattices around a hull.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

#include "bodies/HullPolygon.hpp"
#include "bodies/HullShapes.hpp"
#include "bodies/Pose2.hpp"
#include "fluid/HullPressureForce.hpp"
#include "fluid/HullSampling.hpp"
#include "fluid/PressureSensor.hpp"

using namespace slamsph::fluid;
using slamsph::bodies::HullPolygon;
using slamsph::bodies::Pose2;
using slamsph::bodies::Vec2;

namespace {

constexpr double kRho0 = 1000.0;  // reference density [kg/m^3]
constexpr double kG = 9.81;       // gravity [m/s^2]

/// A world point predicate and a world pressure field.
using Keep = std::function<bool(double, double)>;
using Field = std::function<double(double, double)>;

/// Lattice description: spacing, band width around the hull, offset (fraction of dx).
struct Lattice {
  double dx = 2e-3;
  double band = 0.03;
  Vec2 offset{0.5, 0.5};
};

/// Fluid particles on a world lattice, outside the hull within `band` of it, where keep(x, y);
/// ρ from the Tait law when tait_c0 > 0 (else ρ0), h = 1.3 dx, m = ρ dx².
ParticleSet fill(const HullPolygon& hull, const Pose2& pose, const Lattice& lat, const Field& p,
                 const Keep& keep = nullptr, double tait_c0 = 0.0) {
  ParticleSet ps;
  const Vec2 lo = pose.toWorld(hull.boxMin());
  const double r = norm(hull.boxMax() - hull.boxMin()) + lat.band;
  const int n = static_cast<int>(2.0 * r / lat.dx) + 2;
  const double b_tait = kRho0 * tait_c0 * tait_c0 / 7.0;
  std::int64_t id = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = lo.x - r + (i + lat.offset.x) * lat.dx;
      const double y = lo.y - r + (j + lat.offset.y) * lat.dx;
      const double sd = hull.closestPoint(pose.toBody({x, y})).signed_distance;
      if (!(sd > 0.0 && sd <= lat.band) || (keep && !keep(x, y))) continue;
      const double pj = p(x, y);
      const double rho = tait_c0 > 0.0 ? kRho0 * std::pow(1.0 + pj / b_tait, 1.0 / 7.0) : kRho0;
      ps.addFluid(x, y, 0.0, 0.0, rho, 1.3 * lat.dx, rho * lat.dx * lat.dx, id++);
      ps.p.back() = pj;
    }
  }
  return ps;
}

/// Axis-aligned box [x0, x1] × [y0, y1] in the body frame.
HullPolygon box(double x0, double y0, double x1, double y1) {
  return HullPolygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

/// Shoelace area of a polygon.
double area(const HullPolygon& hull) {
  double a = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    a += cross(hull.vertex(i), hull.vertex((i + 1) % hull.size()));
  }
  return 0.5 * a;
}

/// Shoelace area centroid of a polygon (body frame).
Vec2 centroid(const HullPolygon& hull) {
  Vec2 c;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull.vertex(i);
    const Vec2& b = hull.vertex((i + 1) % hull.size());
    c += cross(a, b) * (a + b);
  }
  return c / (6.0 * area(hull));
}

SensorParams sensorParams(double h, SensorMethod method, double g = kG) {
  SensorParams sp;
  sp.h_m = h;
  sp.method = method;
  sp.gravity_mps2 = g;
  return sp;
}

/// The sensor abscissae used on the Zhao wedge: the keel (window wraps), both bottoms, a side.
std::vector<double> wedgeAbscissae(const HullPolygon& w) {
  return {0.0, abscissaAtHeight(w, 0.02, 1), abscissaAtHeight(w, 0.08, -1),
          abscissaAtHeight(w, 0.2, 1), abscissaAtHeight(w, 0.2, -1)};
}

}  // namespace

TEST(PressureSensor, AbscissaAtHeightFindsTheSide) {
  const HullPolygon w = makeWedge(slamsph::bodies::zhaoWedgeParams());
  for (const int side : {1, -1}) {
    for (const double z : {0.01, 0.1, 0.2}) {
      const Vec2 m = w.pointAt(abscissaAtHeight(w, z, side));
      EXPECT_NEAR(m.y, z, 1e-12);  // keel at y = 0: exact up to round-off
      EXPECT_GT(side * m.x, 0.0);
    }
  }
  EXPECT_EQ(abscissaAtHeight(w, 0.0, -1), 0.0);
  EXPECT_THROW(abscissaAtHeight(w, 1.0, 1), std::invalid_argument);
  EXPECT_THROW(abscissaAtHeight(w, 0.1, 0), std::invalid_argument);
}

TEST(PressureSensor, CandidatesMatchBruteForceAndSkipGhosts) {
  const HullPolygon w = makeWedge(slamsph::bodies::zhaoWedgeParams());
  const Pose2 pose{0.3, -0.1, 0.2};
  ParticleSet ps = fill(w, pose, {}, [](double, double) { return 0.0; });
  const std::size_t n_fluid = ps.fluidCount();
  ps.resizeGhosts(10);  // ghosts sitting on the hull with a huge pressure must never be read
  for (std::size_t g = n_fluid; g < ps.size(); ++g) {
    const Vec2 q =
        pose.toWorld(w.pointAt(0.01 * static_cast<double>(g - n_fluid)) + Vec2{0.0, -1e-3});
    ps.x[g] = q.x;
    ps.y[g] = q.y;
    ps.p[g] = 1e9;
    ps.rho[g] = kRho0;
    ps.h[g] = ps.h[0];
    ps.m[g] = ps.m[0];
  }
  const double d = 0.01;
  const std::vector<std::uint32_t> cand = nearHullCandidates(ps, w, pose, d);
  std::vector<std::uint32_t> brute;
  for (std::uint32_t i = 0; i < n_fluid; ++i) {
    const double sd = w.closestPoint(pose.toBody({ps.x[i], ps.y[i]})).signed_distance;
    if (sd > 0.0 && sd <= d) brute.push_back(i);
  }
  EXPECT_EQ(cand, brute);
  const PressureSensor sensor(w, 0.0, sensorParams(ps.h[0], SensorMethod::Kernel, 0.0));
  EXPECT_EQ(sensor.read(ps, pose).p, 0.0);  // only the zero-pressure fluid is read
  const std::vector<std::uint32_t> ghost{static_cast<std::uint32_t>(n_fluid)};
  EXPECT_THROW(sensor.read(ps, pose, ghost), std::invalid_argument);
}

TEST(PressureSensor, UniformFieldIsReadExactlyByBothMethods) {
  const HullPolygon w = makeWedge(slamsph::bodies::zhaoWedgeParams());
  const Pose2 pose{0.1, 0.2, 0.3};
  const double p0 = 12345.6;
  const ParticleSet ps = fill(w, pose, {}, [&](double, double) { return p0; });
  for (const SensorMethod method : {SensorMethod::ParticleSampling, SensorMethod::Kernel}) {
    const SensorParams sp = sensorParams(ps.h[0], method, 0.0);  // g = 0: the field is uniform
    const std::vector<std::uint32_t> cand =
        nearHullCandidates(ps, w, pose, sensorCandidateDistance(ps, sp));
    for (const double s : wedgeAbscissae(w)) {
      const SensorReading r = PressureSensor(w, s, sp).read(ps, pose, cand);
      EXPECT_TRUE(r.wet);
      EXPECT_NEAR(r.p, p0, 1e-12 * p0);  // a normalised weighted mean of equal values
    }
  }
}

TEST(PressureSensor, HydrostaticCorrectionRecoversTheWallPressure) {
  const HullPolygon w = makeWedge(slamsph::bodies::zhaoWedgeParams());
  const Pose2 pose{0.0, 0.0, 0.05};
  const double y_s = 0.45;  // free surface, above the whole hull
  const Field hydro = [&](double, double y) { return kRho0 * kG * (y_s - y); };
  // Tait densities (c0 = 10 √(g·0.5 m)): ρ_j ≠ ρ0, as in a run, so (36) is not trivially exact.
  const ParticleSet ps = fill(w, pose, {}, hydro, nullptr, 10.0 * std::sqrt(kG * 0.5));
  for (const SensorMethod method : {SensorMethod::ParticleSampling, SensorMethod::Kernel}) {
    SensorParams sp = sensorParams(ps.h[0], method);
    const std::vector<std::uint32_t> cand =
        nearHullCandidates(ps, w, pose, sensorCandidateDistance(ps, sp));
    for (const double s : wedgeAbscissae(w)) {
      sp.hydrostatic_correction = true;
      const PressureSensor with(w, s, sp);
      const double exact = hydro(0.0, with.worldPoint(pose).y);
      const double err_with = std::abs(with.read(ps, pose, cand).p - exact);
      sp.hydrostatic_correction = false;
      const double err_without = std::abs(PressureSensor(w, s, sp).read(ps, pose, cand).p - exact);
      EXPECT_LT(err_with, 0.01 * exact);  // the 1 % target of the brief
      // Where the wall is not vertical the particles sit up to d below M, an error ~ρ g d that
      // (36) removes: it must be well above (5×) the along-wall quadrature error left with it.
      if (std::abs(pose.rotate(w.normalAt(s)).y) > 0.5) {
        EXPECT_GT(err_without, 5.0 * err_with) << "s = " << s;
      }
    }
  }
}

TEST(PressureSensor, DryAndOffHullSensors) {
  const HullPolygon b = box(-0.2, -0.15, 0.2, 0.15);
  const Pose2 pose;
  const Lattice lat{2e-3, 0.02, {0.5, 0.5}};
  const ParticleSet ps = fill(
      b, pose, lat, [](double, double) { return 1e3; }, [](double, double y) { return y < -0.15; });
  const SensorParams sp = sensorParams(ps.h[0], SensorMethod::ParticleSampling);
  const SensorReading top = PressureSensor(b, 0.4 + 0.3 + 0.2, sp).read(ps, pose);
  EXPECT_FALSE(top.wet);
  EXPECT_EQ(top.p, 0.0);
  EXPECT_TRUE(PressureSensor(b, 0.2, sp).read(ps, pose).wet);
  for (const double s : {-1e-6, b.perimeter(), 2.0, std::nan("")}) {
    EXPECT_THROW(PressureSensor(b, s, sp), std::invalid_argument) << s;
    const std::vector<double> abscissae{0.1, s};
    EXPECT_THROW(pressureProfile(ps, b, pose, sp, abscissae, {}), std::invalid_argument);
  }
  SensorParams no_h = sp;
  no_h.h_m = 0.0;
  EXPECT_THROW(PressureSensor(b, 0.1, no_h), std::invalid_argument);
}

TEST(PressureSensor, ProfileMatchesSingleSensors) {
  const HullPolygon w = makeWedge(slamsph::bodies::zhaoWedgeParams());
  const Pose2 pose{0.0, 0.1, -0.1};
  const ParticleSet ps = fill(w, pose, {}, [](double x, double y) { return 1e4 + 3e3 * x - y; });
  const SensorParams sp = sensorParams(ps.h[0], SensorMethod::ParticleSampling);
  const std::vector<std::uint32_t> cand =
      nearHullCandidates(ps, w, pose, sensorCandidateDistance(ps, sp));
  const std::vector<double> abscissae = wedgeAbscissae(w);
  const std::vector<ProfilePoint> prof = pressureProfile(ps, w, pose, sp, abscissae, cand);
  ASSERT_EQ(prof.size(), abscissae.size());
  for (std::size_t k = 0; k < prof.size(); ++k) {
    const PressureSensor sensor(w, abscissae[k], sp);
    const SensorReading r = sensor.read(ps, pose, cand);
    EXPECT_EQ(prof[k].p, r.p);  // same samples, same order: bitwise equal
    EXPECT_EQ(prof[k].wet, r.wet);
    EXPECT_EQ(prof[k].x, r.point.x);
    EXPECT_EQ(prof[k].y, r.point.y);
  }
}

TEST(HullPressureForce, UniformPressureOnAClosedHullHasNoResultant) {
  const double p0 = 5e4;
  const double dx = 2.5e-3;
  const HullPolygon shapes[] = {box(-0.2, -0.1, 0.25, 0.2),
                                makeWedge(slamsph::bodies::zhaoWedgeParams())};
  for (const HullPolygon& hull : shapes) {
    const Pose2 pose{0.05, -0.02, 0.37};
    const ParticleSet ps =
        fill(hull, pose, {dx, 4 * dx, {0.31, 0.77}}, [&](double, double) { return p0; });
    const HullForceParams fp{1.5 * dx, 2.0 * dx, 0.0, true};
    const HullLoad load = hullPressureForce(ps, hull, pose, fp);
    const double perimeter = hull.perimeter();
    // dS_j errs by O(dx) only around the n corners, where the normal turns.
    const double tol_f = p0 * dx * static_cast<double>(hull.size());
    EXPECT_LT(std::hypot(load.fx, load.fy), tol_f);
    const double r_max = norm(hull.boxMax() - hull.boxMin());
    EXPECT_LT(std::abs(load.mz), tol_f * r_max);  // same errors, lever arm ≤ the box diagonal
    EXPECT_NEAR(load.wetted_length, perimeter, 1e-9 * perimeter);  // closed: Σ dS = perimeter
  }
}

TEST(HullPressureForce, OneWettedSideCarriesPTimesItsLength) {
  const double p0 = 2e4;
  const double dx = 2e-3;
  const double len = 0.4;
  const HullPolygon b = box(-0.2, -0.15, 0.2, 0.15);
  const Pose2 pose;
  // Lattice columns at x = −0.2 + (i + ½)dx: the bottom is wet over its whole length.
  const ParticleSet ps = fill(
      b, pose, {dx, 0.02, {0.5, 0.5}}, [&](double, double) { return p0; },
      [](double x, double y) { return y < -0.15 && std::abs(x) < 0.2; });
  for (const double max_gap : {2.0 * dx, dx}) {
    const HullLoad load = hullPressureForce(ps, b, pose, {3.0 * dx, max_gap, kG, false});
    // Each end projection lies dx/2 from the corner but is credited max_gap/2 beyond it; the
    // stretch rounds the corner, so what lies beyond it is on a side, whose normal is ±x: the
    // vertical force is that of the bottom's length exactly, and the sides' pushes cancel.
    const double extra = max_gap - dx;
    EXPECT_NEAR(load.fy, p0 * len, 1e-9 * p0 * len);   // round-off of the sums
    EXPECT_NEAR(load.fx, 0.0, 1e-9 * p0 * len);        // symmetric about x = 0
    EXPECT_NEAR(load.mz, 0.0, 1e-9 * p0 * len * len);  // symmetric about G
    EXPECT_NEAR(load.wetted_length, len + extra, 1e-12);
  }
}

TEST(HullPressureForce, LinearFieldGivesTheExactForceAndMoment) {
  const double dx = 2e-3;
  const double a0 = 3e3;  // p = a0 + b·x (world)
  const double b = 4e4;
  const Vec2 c_body{0.05, -0.3};  // centroid relative to G: G is off the centroid
  const HullPolygon hull = box(-0.2, -0.15, 0.2, 0.15).translated(c_body);
  const double A = area(hull);
  const Pose2 pose{0.1, 0.3, 0.25};
  const ParticleSet ps =
      fill(hull, pose, {dx, 2 * dx, {0.3, 0.6}}, [&](double x, double) { return a0 + b * x; });
  const double d = dx;
  const HullLoad load = hullPressureForce(ps, hull, pose, {d, 2.0 * dx, 0.0, true});
  // −∮ p n dS = −∫ ∇p dA = (−b A, 0); M_z = −∫ (r × ∇p)_z dA = b A (y_c − y_G) (world).
  const Vec2 c_rel = pose.rotate(c_body);
  const double fx_exact = -b * A;
  const double mz_exact = b * A * c_rel.y;
  const double perimeter = hull.perimeter();
  // Each P_j is read up to d off the wall (|Δp| ≤ |b|·d over Σ dS = perimeter), plus the O(dx)
  // corner errors of dS under the largest pressure.
  const double p_max = a0 + std::abs(b) * 0.6;
  const double tol_f = std::abs(b) * d * perimeter + p_max * dx * 4.0;
  EXPECT_NEAR(load.fx, fx_exact, tol_f);
  EXPECT_NEAR(load.fy, 0.0, tol_f);
  const double r_max = norm(hull.boxMax() - hull.boxMin());
  EXPECT_NEAR(load.mz, mz_exact, tol_f * r_max);       // same errors, lever arm ≤ the diagonal
  EXPECT_GT(std::abs(mz_exact), 5.0 * tol_f * r_max);  // the moment is resolved, not noise
}

TEST(HullPressureForce, HydrostaticsGiveTheBuoyancy) {
  const double dx = 2e-3;
  const double y_s = 0.6;
  const Field hydro = [&](double, double y) { return kRho0 * kG * (y_s - y); };
  const HullPolygon shapes[] = {box(-0.2, -0.1, 0.25, 0.2),
                                makeWedge(slamsph::bodies::zhaoWedgeParams())};
  for (const HullPolygon& hull : shapes) {
    const Pose2 pose{0.0, 0.0, 0.1};
    const ParticleSet ps = fill(hull, pose, {dx, 0.02, {0.5, 0.5}}, hydro);
    const HullLoad load = hullPressureForce(ps, hull, pose, {5.0 * 1.3 * dx, 2.0 * dx, kG, true});
    const double buoyancy = kRho0 * kG * area(hull);
    EXPECT_NEAR(load.fy, buoyancy, 0.01 * buoyancy);  // (36) makes P exact: dS errors only
    EXPECT_NEAR(load.fx, 0.0, 0.01 * buoyancy);
    // Buoyancy acts at the centroid C: M_z = ((C − G) × ρ0 g A ŷ)_z; same 1 % times the lever.
    const double mz_exact = pose.rotate(centroid(hull)).x * buoyancy;
    EXPECT_NEAR(load.mz, mz_exact, 0.01 * buoyancy * norm(hull.boxMax() - hull.boxMin()));
  }
}

TEST(PressureSensor, DepthMeanReadsTheFieldAtTheMeanSampledDepth) {
  // A pressure that falls linearly away from a flat wall, p = p_w − G·n (n: distance from the
  // bottom of a box): the particle-sampling sensor averages the particles within d = k·h, so it
  // must read p_w − G·n̄, n̄ the mean depth of the lattice rows within d (every column holds the
  // same rows), whatever the columns in its window. This is the bias that a shallower sensor
  // (output.profile_sampling_k) trades against noise where the pressure falls off the wall.
  const HullPolygon b = box(-0.2, -0.15, 0.2, 0.15);
  const Pose2 pose;
  const Lattice lat{2e-3, 0.03, {0.5, 0.5}};
  const double p_w = 5e4, grad = 2e6;  // [Pa], [Pa/m]: 60 kPa over the 30 mm band
  const auto depth = [](double y) { return -0.15 - y; };
  const ParticleSet ps = fill(
      b, pose, lat, [&](double, double y) { return p_w - grad * depth(y); },
      [&](double, double y) { return y < -0.15; });
  std::size_t mid = 0;  // a column under the bottom's middle, where the sensor reads
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (std::abs(ps.x[i]) < std::abs(ps.x[mid])) mid = i;
  }
  std::vector<double> rows;  // the rows' depths below the bottom, from that column
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.x[i] == ps.x[mid]) rows.push_back(depth(ps.y[i]));
  }
  double bias_k1 = 0.0;
  for (const double k : {1.0, 2.0, 5.0}) {
    SensorParams sp = sensorParams(ps.h[0], SensorMethod::ParticleSampling, 0.0);
    sp.k = k;
    double sum = 0.0;
    int count = 0;
    for (const double n : rows) {
      if (n > 0.0 && n <= k * sp.h_m) {
        sum += n;
        ++count;
      }
    }
    ASSERT_GT(count, 0) << "k = " << k;
    const SensorReading r = PressureSensor(b, 0.2, sp).read(ps, pose);      // the bottom's middle
    EXPECT_NEAR(r.p, p_w - grad * sum / count, 1e-9 * p_w) << "k = " << k;  // round-off only
    if (k == 1.0) bias_k1 = p_w - r.p;
    if (k == 5.0) {
      EXPECT_GT(p_w - r.p, 3.0 * bias_k1);  // n̄ grows about as d/2
    }
  }
}
