#pragma once
/// @file BodyState.hpp
/// Plain data that crosses the rigid-body interface of the coupling (Oger et al. 2006 §5-7):
/// the state of G, the fluid wrench about G, the accelerations, and the set of free DOFs.
/// Everything is 2-D in the x–y plane (y up), per unit length of the section, SI units.

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bodies/Pose2.hpp"
#include "bodies/Twist2.hpp"
#include "bodies/Wrench2.hpp"

namespace slamsph::coupling {

/// Kinematic state of a planar rigid body: its pose (position of G and heading) and its twist
/// (their rates), world frame; the six numbers the coupled RK3 integrates, as x, y, θ, vx, vy, ω.
struct BodyState : bodies::Pose2, bodies::Twist2 {
  /// The position part.
  const bodies::Pose2& pose() const { return *this; }
  /// The velocity part.
  const bodies::Twist2& twist() const { return *this; }
};

/// Accelerations of G and the angular acceleration; zero for a DOF that is not free.
struct BodyAcceleration {
  double ax = 0.0;     ///< acceleration of G along x [m/s²]
  double ay = 0.0;     ///< acceleration of G along y [m/s²]
  double alpha = 0.0;  ///< angular acceleration about ẑ [rad/s²]
};

/// The symplectic corrector of a free body (fluid/SymplecticStep.hpp): from the state s0 at the
/// start of the step and the mid-step accelerations a, v = v0 + Δt·a, x = x0 + ½Δt·(v0 + v).
inline BodyState symplecticCorrected(const BodyState& s0, const BodyAcceleration& a, double dt) {
  BodyState s;
  s.vx = s0.vx + dt * a.ax;
  s.vy = s0.vy + dt * a.ay;
  s.omega = s0.omega + dt * a.alpha;
  s.x = s0.x + 0.5 * dt * (s0.vx + s.vx);
  s.y = s0.y + 0.5 * dt * (s0.vy + s.vy);
  s.theta = s0.theta + 0.5 * dt * (s0.omega + s.omega);
  return s;
}

/// One planar degree of freedom, as a bit of a DofSet.
enum class Dof : unsigned {
  X = 1,     ///< translation of G along x (sway / surge)
  Y = 2,     ///< translation of G along y (heave)
  Theta = 4  ///< rotation about ẑ (roll)
};

/// Set of free degrees of freedom (a bit set over Dof).
class DofSet {
 public:
  /// The empty set.
  constexpr DofSet() = default;
  /// The set of the listed DOFs.
  constexpr DofSet(std::initializer_list<Dof> dofs) {
    for (Dof d : dofs)
      insert(d);
  }
  /// All three planar DOFs {x, y, theta}.
  static constexpr DofSet all() { return {Dof::X, Dof::Y, Dof::Theta}; }

  /// Adds `d` to the set.
  constexpr void insert(Dof d) { bits_ |= static_cast<unsigned>(d); }
  /// True when `d` is in the set.
  constexpr bool contains(Dof d) const { return (bits_ & static_cast<unsigned>(d)) != 0u; }
  /// True when no DOF is free.
  constexpr bool empty() const { return bits_ == 0u; }
  /// Number of free DOFs (0 to 3).
  constexpr int count() const {
    return static_cast<int>(contains(Dof::X)) + static_cast<int>(contains(Dof::Y)) +
           static_cast<int>(contains(Dof::Theta));
  }
  /// The raw bits (an OR of Dof values).
  constexpr unsigned bits() const { return bits_; }
  /// Sets are equal when they hold the same DOFs.
  friend constexpr bool operator==(DofSet a, DofSet b) { return a.bits_ == b.bits_; }

 private:
  unsigned bits_ = 0u;
};

/// The DOF named "x", "y" or "theta"; throws std::invalid_argument for another name.
inline Dof parseDof(std::string_view name) {
  if (name == "x") return Dof::X;
  if (name == "y") return Dof::Y;
  if (name == "theta") return Dof::Theta;
  throw std::invalid_argument("unknown degree of freedom '" + std::string(name) +
                              "' (expected one of: x, y, theta)");
}

/// The name of a DOF ("x", "y" or "theta"), the inverse of parseDof.
inline std::string dofName(Dof d) {
  switch (d) {
    case Dof::X:
      return "x";
    case Dof::Y:
      return "y";
    case Dof::Theta:
      return "theta";
  }
  return "?";
}

/// The set of the named DOFs; throws std::invalid_argument for an unknown or repeated name.
inline DofSet parseDofSet(const std::vector<std::string>& names) {
  DofSet set;
  for (const std::string& name : names) {
    const Dof d = parseDof(name);
    if (set.contains(d)) {
      throw std::invalid_argument("degree of freedom '" + name + "' is listed twice");
    }
    set.insert(d);
  }
  return set;
}

/// Names of the DOFs in the set, in the order x, y, theta, joined by ", " (e.g. "x, y").
inline std::string toString(DofSet set) {
  std::string out;
  for (Dof d : {Dof::X, Dof::Y, Dof::Theta}) {
    if (!set.contains(d)) continue;
    if (!out.empty()) out += ", ";
    out += dofName(d);
  }
  return out;
}

}  // namespace slamsph::coupling
