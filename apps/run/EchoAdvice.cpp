/// @file EchoAdvice.cpp
#include "apps/run/EchoAdvice.hpp"

#include <cstdio>
#include <limits>

#include "apps/run/EntryKinematics.hpp"
#include "apps/run/ResolutionAdvisor.hpp"
#include "apps/scene/SceneBuilder.hpp"

namespace slamsph::app {

std::optional<Echo> firstEcho(const BodyConfig& body, const CaseConfig& cfg) {
  const std::optional<double> contact = contactTime(body, cfg);
  if (!contact) return std::nullopt;
  const fluid::WallSet walls = tankWalls(cfg);
  const double x = keelGeometry(body).keel_x_m, y = surfaceHeight(cfg);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const double d = walls.facingDistance(k, x, y);
    if (d >= 0.0 && d < nearest) nearest = d;
  }
  if (!(nearest < std::numeric_limits<double>::infinity())) return std::nullopt;
  return Echo{*contact, nearest, *contact + 2.0 * nearest / cfg.fluid.c0_ms};
}

std::string echoWarnings(const CaseConfig& cfg) {
  std::string out;
  char line[768];
  for (const BodyConfig& body : cfg.bodies) {
    // Only the slamming phase, up to the end time or knuckle wetting (Wagner's scales): a long
    // run past it (a body sinking for a second) holds many echoes, and the impact is over.
    const std::optional<EntryScales> entry = entryScales(cfg, body);
    const std::optional<Echo> echo = firstEcho(body, cfg);
    if (!entry || !echo) continue;
    const double slam_end = entry->contact_s + entry->duration_s;
    if (echo->return_s >= slam_end) continue;
    // The distance that brings the echo back 10 % after the slamming phase.
    const double needed = 1.1 * 0.5 * cfg.fluid.c0_ms * entry->duration_s;
    std::snprintf(line, sizeof line,
                  "warning: body \"%s\": the impact's pressure wave, reflected by the tank wall "
                  "%.3g m away, is back at the body at t = %.4g s (2·d/c0 after contact, c0 = %g "
                  "m/s), before the impact ends at %.4g s (%s): the loads after it include the "
                  "tank's echo. Put the walls at least %.3g m from the contact point "
                  "(tank.radius_m, or the tank's width and depth), or end the run before it\n",
                  body.name.c_str(), echo->distance_m, echo->return_s, cfg.fluid.c0_ms, slam_end,
                  entry->knuckles_first ? "knuckle wetting" : "the end time", needed);
    out += line;
  }
  return out;
}

}  // namespace slamsph::app
