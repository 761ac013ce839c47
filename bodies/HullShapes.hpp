#pragma once
/// @file HullShapes.hpp
/// Builders of hull sections (wedges, polygonal cylinders, polygons read from CSV).

#include <cstddef>
#include <numbers>
#include <optional>
#include <string>

#include "bodies/HullPolygon.hpp"
#include "bodies/Vec2.hpp"

namespace slamsph::bodies {

/// Which point of a wedge becomes the body-frame origin G.
enum class WedgeOrigin {
  Keel,      ///< the keel (lowest point of the unheeled wedge)
  Centroid,  ///< the area centroid (uniform section), computed after the heel
  Given      ///< WedgeParams::given_origin_m, a point given relative to the keel
};

/// Geometry of a wedge section, the 2-D ship section whose water entry Oger et al. 2006
/// simulate. Body frame: y up, starboard = +x, port = −x. Built with the keel at (0, 0), the
/// knuckles at (±half_breadth, half_breadth·tan β), vertical sides of side_height above the
/// higher knuckle, and a flat top; then heeled, then shifted so that G is the origin.
struct WedgeParams {
  double deadrise_rad = std::numbers::pi / 6.0;  ///< deadrise β (starboard, and port when unset)
  std::optional<double> port_deadrise_rad;       ///< port deadrise if it differs (asymmetric)
  double half_breadth_m = 0.25;                  ///< keel-to-knuckle horizontal distance [m]
  double side_height_m = 0.0;  ///< vertical sides above the higher knuckle; 0: flat top at it
  double heel_rad = 0.0;       ///< heel: CCW rotation about the keel (starboard side up) [rad]
  WedgeOrigin origin = WedgeOrigin::Keel;  ///< which point is G
  Vec2 given_origin_m;  ///< G relative to the keel, unheeled axes (WedgeOrigin::Given) [m]
};

/// The Zhao, Faltinsen & Aarsnes (1996) drop-test section used by Oger et al. 2006: 30°
/// deadrise, breadth 0.5 m (knuckles at half-breadth 0.25 m, keel-to-knuckle height
/// 0.25·tan 30° = 0.1443 m), vertical sides above. The side height is not part of the
/// published bottom geometry (the sides stay dry during the impact); 0.15 m is this code's
/// choice. Origin: the keel (set `origin` to change it).
WedgeParams zhaoWedgeParams(double side_height_m = 0.15);

/// Wedge polygon, counter-clockwise from the keel. A vertical side whose height would be zero
/// is left out (no zero-length edges). Heel is a rotation about the keel; G, given relative to
/// the keel, rotates with the hull, so the shape relative to G does not depend on the choice of
/// rotation point (only the world placement would). Throws std::invalid_argument unless
/// 0 ≤ β < π/2 on both sides, half_breadth > 0, side_height ≥ 0 and every value is finite.
HullPolygon makeWedge(const WedgeParams& params);

/// Regular n-gon inscribed in the circle of radius R centred at the origin, vertex 0 at the
/// bottom (0, −R) so that the first contact with a flat free surface is a vertex. Its area
/// (n/2)R² sin(2π/n) and polar moment (n/12)R⁴ sin(2π/n)(2 + cos(2π/n)) fall short of πR² and
/// πR⁴/2 by the polygon error, relative ≈ (2π/n)²/6 and (2π/n)²/3. Throws std::invalid_argument
/// unless R > 0 and n ≥ 3.
HullPolygon makeCylinder(double radius_m, std::size_t n_segments);

/// Reads polygon vertices from a CSV file of `x_m,y_m` rows [m]. Blank lines and lines whose
/// first non-blank character is `#` are skipped; the first remaining line may be a header
/// (neither field a number). A last vertex equal to the first (closed ring) is dropped.
/// Throws std::runtime_error naming the file (and the line for a malformed row) when the file
/// cannot be read, a row is not two finite numbers, or the polygon fails validation
/// (HullPolygon: then "PATH:LINE: ... (lines L1 and L2)" with the lines of the vertices at
/// fault, or "PATH: ..." when the polygon as a whole is, e.g. clockwise).
HullPolygon readPolygonCsv(const std::string& path);

}  // namespace slamsph::bodies
