/// @file test_echo_advice.cpp
/// firstEcho / echoWarnings (apps/run/EchoAdvice.hpp): the impact's pressure wave returns from
/// the nearest tank wall after 2·d/c0, d the distance from the contact point (by hand: the
/// centre of a half disc is R from its whole arc; in a rectangle, the bottom or a side wall).
#include <gtest/gtest.h>

#include <string>

#include "apps/case/CaseLoader.hpp"
#include "apps/run/EchoAdvice.hpp"

namespace {

using slamsph::app::CaseConfig;
using slamsph::app::loadCase;

CaseConfig wedgeCase(const std::vector<std::string>& sets) {
  return loadCase(std::string(SLAMSPH_SOURCE_DIR) + "/cases/wedge30_constant_velocity.toml", sets);
}

TEST(EchoAdvice, HalfDiscReturnsAfterTwoRadiiOverC0) {
  // The wedge touches the water at t = 0 at the disc's centre: d = R = 3.6 m.
  const CaseConfig cfg = wedgeCase({"fluid.c0_ms=1280", "time.end_s=0.006"});
  const auto echo = slamsph::app::firstEcho(cfg.bodies.at(0), cfg);
  ASSERT_TRUE(echo.has_value());
  EXPECT_NEAR(echo->distance_m, 3.6, 1e-12);
  EXPECT_NEAR(echo->return_s, 2.0 * 3.6 / 1280.0, 1e-15);
  // 5.625 ms < 6 ms: warned, with the wall distance that brings it back after the end.
  const std::string warned = slamsph::app::echoWarnings(cfg);
  EXPECT_NE(warned.find("t = 0.005625 s"), std::string::npos) << warned;
  EXPECT_NE(warned.find("at least 4.22 m"), std::string::npos) << warned;
  // At the case's own c0 (160 m/s) the echo returns after 45 ms, long after its 12 ms.
  EXPECT_TRUE(slamsph::app::echoWarnings(wedgeCase({})).empty());
  EXPECT_TRUE(slamsph::app::echoWarnings(
                  wedgeCase({"fluid.c0_ms=1280", "time.end_s=0.006", "tank.radius_m=5"}))
                  .empty());
}

TEST(EchoAdvice, OnlyWithinTheImpact) {
  // At 10° the knuckles of the case's 0.25 m half-breadth wet at 4.6 ms (Wagner), before the echo
  // of 5.6 ms: the impact is over, no warning; with a 0.5 m half-breadth they wet at 9.1 ms.
  const std::vector<std::string> sets{"fluid.c0_ms=1280", "time.end_s=0.006",
                                      "body.wedge.hull.deadrise_deg=10"};
  EXPECT_TRUE(slamsph::app::echoWarnings(wedgeCase(sets)).empty());
  std::vector<std::string> wide = sets;
  wide.push_back("body.wedge.hull.half_breadth_m=0.5");
  EXPECT_NE(slamsph::app::echoWarnings(wedgeCase(wide)).find("before the impact ends at 0.006 s"),
            std::string::npos);
}

TEST(EchoAdvice, RectangleReturnsFromTheNearerOfBottomAndSide) {
  // A rectangle 1 m wide, water 0.6 m deep, the keel 0.2 m from the left wall: the side is nearer.
  // (The test places the keel in x only; firstEcho takes it at the still-water level.)
  CaseConfig cfg = wedgeCase({});  // then changed in place: the loader's checks are not the point
  cfg.tank.shape = slamsph::app::TankShape::Rectangle;
  cfg.tank.width_m = 1.0;
  cfg.tank.height_m = 1.0;
  cfg.fluid.layout = slamsph::app::LayoutKind::Blocks;
  cfg.fluid.blocks = {{0.0, 1.0, 0.0, 0.6}};
  cfg.bodies.at(0).x_m += 0.2;  // hull reference point: the keel starts at the surface
  auto echo = slamsph::app::firstEcho(cfg.bodies.at(0), cfg);
  ASSERT_TRUE(echo.has_value());
  EXPECT_NEAR(echo->distance_m, 0.2, 1e-12);
  cfg.bodies.at(0).x_m += 0.3;  // at mid-width the sides (0.5 m) are nearer than the bottom (0.6)
  echo = slamsph::app::firstEcho(cfg.bodies.at(0), cfg);
  ASSERT_TRUE(echo.has_value());
  EXPECT_NEAR(echo->distance_m, 0.5, 1e-12);
}

}  // namespace
