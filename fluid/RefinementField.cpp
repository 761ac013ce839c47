#include "fluid/RefinementField.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slamsph::fluid {

RefinementField::RefinementField(std::vector<RefinementZone> zones, double h_max, double growth,
                                 double h_over_dx)
    : zones_(std::move(zones)), h_max_(h_max), slope_((growth - 1.0) * h_over_dx) {
  if (!(h_max > 0.0) || !(growth > 1.0) || !(h_over_dx > 0.0)) {
    throw std::invalid_argument("refinement field: h_max > 0, growth > 1 and h/dx > 0 expected");
  }
  for (const RefinementZone& z : zones_) {
    const bool sized =
        z.kind == RefinementZone::Kind::Disc ? z.radius_m >= 0.0 : z.band_m >= 0.0 && z.hull >= 0;
    if (!(z.h_m > 0.0) || !sized) {
      throw std::invalid_argument(
          "refinement zone: h > 0 and a size >= 0 (a band: a hull) expected");
    }
  }
}

double RefinementField::targetH(double x, double y, double t, const WallSet& walls) const {
  double h = h_max_;
  for (const RefinementZone& z : zones_) {
    double dist = 0.0;
    if (z.kind == RefinementZone::Kind::Disc) {
      const double cx = z.x_m + z.vx_ms * t, cy = z.y_m + z.vy_ms * t;
      dist = std::max(0.0, std::hypot(x - cx, y - cy) - z.radius_m);
    } else {
      // The distance from the hull's bounding circle bounds the distance from the hull from
      // below: where even that bound puts the target above the present h, the exact distance
      // (a closest-point search over the hull's edges) cannot lower it.
      const bodies::Pose2& g = walls.hullMotion(z.hull).pose;
      const double lower = std::hypot(x - g.x, y - g.y) - walls.hullRadius(z.hull) - z.band_m;
      if (z.h_m + slope_ * lower >= h) continue;
      dist = std::max(0.0, walls.hullDistance(z.hull, x, y) - z.band_m);
    }
    h = std::min(h, z.h_m + slope_ * dist);
  }
  return h;
}

double RefinementField::hullBandHError(const ParticleSet& ps, std::span<const double> target_h,
                                       const WallSet& walls) const {
  double worst = 0.0;
  for (const RefinementZone& z : zones_) {
    if (z.kind != RefinementZone::Kind::HullBand) continue;
    const double reach = 2.0 * z.h_m;
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
      if (target_h[i] > z.h_m * (1.0 + 1e-9)) continue;  // outside the band
      if (walls.hullDistance(z.hull, ps.x[i], ps.y[i]) >= reach) continue;
      worst = std::max(worst, std::abs(ps.h[i] / z.h_m - 1.0));
    }
  }
  return worst;
}

}  // namespace slamsph::fluid
