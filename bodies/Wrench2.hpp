#pragma once
/// @file Wrench2.hpp
/// Planar load on a rigid body: force and moment about G, per unit length.

namespace slamsph::bodies {

/// Force and moment about G per unit length of the section, world frame: the load of the
/// fluid on a hull (Oger et al. 2006 (41)-(42), or the ghost exchange) and the load a body
/// backend is given. Gravity is never part of it: the body dynamics add it.
struct Wrench2 {
  double fx = 0.0;  ///< force along x [N/m]
  double fy = 0.0;  ///< force along y [N/m]
  double mz = 0.0;  ///< moment about G, axis ẑ, counter-clockwise positive [N·m/m]
};

}  // namespace slamsph::bodies
