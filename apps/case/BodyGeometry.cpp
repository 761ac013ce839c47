#include "apps/case/BodyGeometry.hpp"

#include <numbers>
#include <stdexcept>

#include "bodies/Angle.hpp"
#include "bodies/HullShapes.hpp"

namespace slamsph::app {

namespace {
using bodies::kDeg;
}

bodies::HullPolygon hullInShapeFrame(const BodyConfig& b) {
  switch (b.hull.shape) {
    case HullShapeKind::Wedge: {
      bodies::WedgeParams w;
      w.deadrise_rad = b.hull.wedge.deadrise_deg * kDeg;
      if (b.hull.wedge.port_deadrise_deg > 0.0)
        w.port_deadrise_rad = b.hull.wedge.port_deadrise_deg * kDeg;
      w.half_breadth_m = b.hull.wedge.half_breadth_m;
      w.side_height_m = b.hull.wedge.side_height_m;
      return bodies::makeWedge(w);
    }
    case HullShapeKind::Cylinder:
      return bodies::makeCylinder(b.hull.cylinder.radius_m,
                                  static_cast<std::size_t>(b.hull.cylinder.segments));
    case HullShapeKind::Polygon:
      return bodies::readPolygonCsv(b.hull.polygon.polygon_csv);
  }
  throw std::logic_error("unknown hull shape");
}

bodies::Vec2 centreOfGravity(const BodyConfig& b, const bodies::HullPolygon& shape) {
  return b.cog_given ? bodies::Vec2{b.cog_x_m, b.cog_y_m} : bodies::polygonCentroid(shape);
}

bodies::MassProperties bodyMassProperties(const BodyConfig& b, const bodies::HullPolygon& shape) {
  const bodies::Vec2 g = centreOfGravity(b, shape);
  bodies::MassProperties mp{0.0, 0.0};
  if (b.density_kgm3 > 0.0) {
    // Uniform section: I about the centroid, shifted to G (parallel axes).
    mp = bodies::shiftedToPoint(bodies::massPropertiesFromDensity(shape, b.density_kgm3),
                                g - bodies::polygonCentroid(shape));
  }
  if (b.mass_kg_per_m > 0.0) {
    const double ratio = mp.mass_kg_per_m > 0.0 ? b.mass_kg_per_m / mp.mass_kg_per_m : 0.0;
    mp.mass_kg_per_m = b.mass_kg_per_m;
    mp.inertia_kgm2_per_m *= ratio;  // same mass distribution, scaled to the given mass
  }
  if (b.radius_of_gyration_m > 0.0) {
    mp.inertia_kgm2_per_m = mp.mass_kg_per_m * b.radius_of_gyration_m * b.radius_of_gyration_m;
  }
  if (b.inertia_kgm2_per_m > 0.0) mp.inertia_kgm2_per_m = b.inertia_kgm2_per_m;
  return mp;
}

}  // namespace slamsph::app
