#pragma once
/// @file RefinementField.hpp
/// The smoothing length a particle should have where it is: refinement zones (a disc fixed in
/// space or travelling at a constant velocity, or a band around a hull), each with its target h,
/// and a smooth rise between them, for adaptive particle refinement (ParticleRefinement.hpp).

#include <span>
#include <vector>

#include "fluid/ParticleSet.hpp"
#include "fluid/WallSet.hpp"

namespace slamsph::fluid {

/// One zone of the target-h field.
struct RefinementZone {
  /// Where the zone is.
  enum class Kind : unsigned char {
    Disc,     ///< a disc of `radius_m` about a centre that moves at a constant velocity
    HullBand  ///< the fluid within `band_m` of hull `hull`, following the hull
  };
  Kind kind = Kind::Disc;  ///< which zone
  double h_m = 0.0;        ///< target smoothing length inside the zone [m]
  double x_m = 0.0;        ///< disc centre at t = 0 [m]
  double y_m = 0.0;        ///< disc centre at t = 0 [m]
  double vx_ms = 0.0;      ///< disc velocity [m/s]
  double vy_ms = 0.0;      ///< disc velocity [m/s]
  double radius_m = 0.0;   ///< disc radius [m]
  int hull = -1;           ///< hull of a band (index in the WallSet)
  double band_m = 0.0;     ///< band width from the hull boundary [m]
};

/// Target smoothing length h_t(x, t) = min(h_max, min over zones of h_z + s·dist_z(x, t)),
/// dist_z the distance outside zone z. The slope s = (g − 1)·h/Δx is that of the graded layout of
/// Oger et al. 2006 (38), h_{i+1} = g·h_i from one ring of spacing Δx_i = h_i/(h/Δx) to the next,
/// so that with g = 1.03 a zone's edge grades as the paper's layout does.
class RefinementField {
 public:
  /// Zones, the coarsest h anywhere [m], the growth g per ring and h/Δx.
  RefinementField(std::vector<RefinementZone> zones, double h_max, double growth, double h_over_dx);
  /// Target h at (x, y) at time t [m]; `walls` places the hull bands.
  double targetH(double x, double y, double t, const WallSet& walls) const;
  /// The resolution a body sees: the largest |h_i/h_z − 1| over the fluid rows within 2·h_z of
  /// the hull of a hull band, h_z the band's h (rows whose `target_h` is above h_z, outside
  /// every band, do not count); 0 without bands or rows there.
  double hullBandHError(const ParticleSet& ps, std::span<const double> target_h,
                        const WallSet& walls) const;
  /// The zones.
  const std::vector<RefinementZone>& zones() const { return zones_; }
  /// Slope s of the target h outside a zone [-].
  double slope() const { return slope_; }

 private:
  std::vector<RefinementZone> zones_;
  double h_max_;
  double slope_;
};

}  // namespace slamsph::fluid
