// The aero flight model (--flight aero, core/flight/aerodynamics.h), judged in simulated time
// at the simulation's fixed 120 Hz: it trims in level flight, a released stick levels the wings
// with the assist, a slow nose-high climb stalls and drops the nose, a dive gains speed (and no
// more than its height buys), banking turns, and the lever stays where it was left.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/flight/flight_model.h"

namespace sky {
namespace {

constexpr double kStep = 1.0 / 120.0;
const GroundQuery kSea;  // open sea: all the sky to fall through

FlightParams aero(bool assist = true) {
  FlightParams p;
  p.model = FlightPreset::Aero;
  p.levelAssist = assist;
  return p;
}

// Flies `seconds` in fixed steps; `each` sees the model after every step.
template <class Each>
void fly(FlightModel& m, const FlightInput& in, double seconds, Each each) {
  const int steps = static_cast<int>(std::lround(seconds / kStep));
  for (int i = 0; i < steps; ++i) {
    m.step(in, kStep, kSea);
    each(m);
  }
}
void fly(FlightModel& m, const FlightInput& in, double seconds) {
  fly(m, in, seconds, [](const FlightModel&) {});
}

double degrees(double radians) { return radians * 57.29577951308232; }

TEST(AeroModel, AStartInAirTooThinToFlySinksUntilItCarries) {
  // Up to the highest start (50 km) and beyond it the trim stays a number (it stops at the stall
  // where no angle holds the plane up) and the plane falls, finite, instead of becoming NaN.
  for (const double height : {20000.0, 50000.0, 100000.0}) {
    const LevelTrim trim = levelFlightTrim(AeroParams{}, FlightParams{}.cruiseSpeed, height);
    EXPECT_TRUE(std::isfinite(trim.alpha) && std::isfinite(trim.lever)) << height;
    EXPECT_LE(trim.alpha, AeroParams{}.stallAngle) << height;
    FlightModel m(aero());
    m.reset({0.0, height, 0.0}, 0.0);
    fly(m, {}, 20.0, [&](const FlightModel& f) {
      ASSERT_TRUE(std::isfinite(f.state().position.y) && std::isfinite(f.state().velocity.y)) << height;
    });
    EXPECT_LT(m.state().position.y, height - 100.0) << "nothing holds it up at " << height << " m";
  }
}

TEST(AeroModel, LiftGrowsWithTheAngleOfAttackUpToTheStallThenFalls) {
  const AeroParams p;
  EXPECT_DOUBLE_EQ(liftCoefficient(p, 0.0), p.liftAtZero);
  EXPECT_GT(liftCoefficient(p, 0.1), liftCoefficient(p, 0.05));
  const double peak = liftCoefficient(p, p.stallAngle);
  EXPECT_LT(liftCoefficient(p, p.stallAngle + 0.05), peak);
  EXPECT_NEAR(liftCoefficient(p, p.stallAngle + p.stallWidth), p.stallLift * peak, 1e-12);
  EXPECT_NEAR(liftCoefficient(p, 1.0), p.stallLift * peak, 1e-12) << "a deep stall still has some lift";
  EXPECT_LT(liftCoefficient(p, p.negativeStallAngle - 0.1), 0.0);
  EXPECT_GT(airDensity(p, 0.0), airDensity(p, 3000.0));
  EXPECT_NEAR(airDensity(p, p.densityScaleHeight), p.seaLevelDensity / std::exp(1.0), 1e-12);
}

TEST(AeroModel, HandsOffItTrimsInLevelFlightAtCruiseSpeed) {
  // Spawned at cruise speed with the lever where it holds that speed, stick released: after a
  // minute it is still level (within 10 m and 1 m/s) and on its heading.
  FlightModel m(aero());
  m.reset({0.0, 1000.0, 0.0}, 0.0);
  const double lever = m.state().lever;
  EXPECT_GT(lever, 0.1);
  EXPECT_LT(lever, 0.5);
  double lowest = 1e9, highest = -1e9;
  fly(m, {}, 60.0, [&](const FlightModel& f) {
    lowest = std::min(lowest, f.state().position.y);
    highest = std::max(highest, f.state().position.y);
  });
  EXPECT_NEAR(m.state().speed, m.params().cruiseSpeed, 1.0);
  EXPECT_GT(lowest, 990.0);
  EXPECT_LT(highest, 1010.0);
  EXPECT_NEAR(m.state().position.z, 0.0, 1.0);
  EXPECT_NEAR(m.state().position.x, 60.0 * m.params().cruiseSpeed, 60.0);
  EXPECT_FALSE(m.state().stallWarning);
  EXPECT_EQ(m.state().lever, lever) << "no input, no lever travel";
}

TEST(AeroModel, WithoutTheAssistItTrimsAtCruiseSpeedToo) {
  // No flight-path hold to hide a trim error: the weathercock pulls the nose to the trimmed
  // angle of attack, which flies level at cruise speed.
  FlightModel m(aero(false));
  m.reset({0.0, 1000.0, 0.0}, 0.0);
  fly(m, {}, 60.0);
  EXPECT_NEAR(m.state().position.y, 1000.0, 10.0);
  EXPECT_NEAR(m.state().speed, m.params().cruiseSpeed, 1.0);
}

TEST(AeroModel, SwitchingModelsLevelsAndForgetsTheHeldPath) {
  // Climbing steeply, released (the assist holds that climb), then classic and back to aero:
  // level at cruise speed, and it stays level rather than returning to the old climb.
  FlightModel m(aero());
  m.reset({0.0, 1000.0, 0.0}, 0.0);
  FlightInput pull;
  pull.pitch = 0.6;
  fly(m, pull, 1.0);
  fly(m, {}, 1.0);
  ASSERT_GT(m.state().heldPath, 0.1);
  FlightParams classic = m.params();
  classic.model = FlightPreset::Classic;
  m.setParams(classic);
  m.setParams(aero());
  EXPECT_EQ(m.state().heldPath, 0.0);
  const double y = m.state().position.y;
  fly(m, {}, 10.0);
  EXPECT_NEAR(m.state().position.y, y, 10.0);
}

TEST(AeroModel, TheAssistDoesNotRollAPulledLoopIntoAnImmelmann) {
  // Full back stick from fast level flight: over the top (upside down) the leveller waits, so
  // the loop comes round with the wings where they were (the heading stays).
  FlightModel m(aero());
  m.reset({0.0, 1500.0, 0.0}, 0.0);
  FlightInput boost;
  boost.boost = true;
  fly(m, boost, 30.0);  // speed for a loop
  FlightInput loop;
  loop.pitch = 1.0;
  loop.boost = true;
  bool inverted = false;
  double rolled = 0.0;  // the most the wings left the loop's plane (|sin(roll)|)
  fly(m, loop, 7.5, [&](const FlightModel& f) {
    inverted = inverted || f.up().y < -0.9;
    if (std::abs(f.front().y) < 0.9) rolled = std::max(rolled, std::abs(std::sin(f.roll())));
  });
  ASSERT_TRUE(inverted) << "it went over the top";
  EXPECT_LT(rolled, 0.05) << "the leveller rolled the wings in the loop";
  const double heading = m.state().headingDegrees();
  EXPECT_TRUE(heading < 10.0 || heading > 350.0) << "not the loop's own heading after it: " << heading;
  EXPECT_LT(std::abs(degrees(m.pitch())), 20.0) << "a loop in about 7.5 s ends near level";
}

TEST(AeroModel, GravityPullsWhatLiftDoesNotHold) {
  // Upside down with the stick released and the assist off, the lift points at the ground: it
  // falls, as the classic model never did.
  FlightModel m(aero(false));
  m.reset({0.0, 2000.0, 0.0}, 0.0);
  FlightInput roll;
  roll.roll = 1.0;
  for (int i = 0; i < 400 && std::abs(degrees(m.roll())) < 170.0; ++i) m.step(roll, kStep, kSea);
  ASSERT_GT(std::abs(degrees(m.roll())), 170.0);
  const double before = m.state().position.y;
  fly(m, {}, 5.0);
  EXPECT_LT(m.state().position.y, before - 100.0);
}

TEST(AeroModel, AReleasedStickLevelsTheWingsWithTheAssist) {
  FlightInput roll;
  roll.roll = 1.0;
  for (const bool assist : {true, false}) {
    FlightModel m(aero(assist));
    m.reset({0.0, 1500.0, 0.0}, 0.0);
    fly(m, roll, 0.5);  // about 50 degrees of bank
    ASSERT_GT(degrees(m.roll()), 35.0);
    fly(m, {}, 3.0);
    if (assist) {
      EXPECT_LT(std::abs(degrees(m.roll())), 5.0) << "within 3 s";
    } else {
      EXPECT_GT(std::abs(degrees(m.roll())), 25.0) << "without the assist the bank stays";
    }
  }
}

// From any bank the stick left it in (the phone's repro: a held drag down-left rolled the plane
// past inverted, nose low), letting go rolls the wings back to level with the assist.
TEST(AeroModel, AReleasedStickLevelsTheWingsFromAnyBank) {
  for (const double bank : {100.0, 136.0, 170.0}) {
    FlightModel m(aero());
    m.reset({0.0, 3000.0, 0.0}, 0.0);
    FlightInput drag;
    drag.roll = -0.67;
    drag.pitch = -0.5;
    double seconds = 0.0;
    while (degrees(-m.roll()) < bank && seconds < 10.0) {
      fly(m, drag, kStep);
      seconds += kStep;
    }
    ASSERT_GE(degrees(-m.roll()), bank) << "the drag did not roll the plane that far";
    fly(m, {}, 8.0);
    std::printf("bank %.0f deg after %.2f s of the drag: 8 s after letting go roll %.1f, pitch %.1f deg\n", bank, seconds,
                degrees(m.roll()), degrees(m.pitch()));
    EXPECT_LT(std::abs(degrees(m.roll())), 10.0) << "from " << bank << " degrees of bank";
    EXPECT_GT(m.state().position.y, 1000.0) << "it fell out of the sky on the way";
  }
}

TEST(AeroModel, BankingTurnsThePlane) {
  FlightModel m(aero(false));
  m.reset({0.0, 1500.0, 0.0}, 0.0);
  FlightInput roll;
  roll.roll = 1.0;
  fly(m, roll, 0.3);  // about 30 degrees right
  FlightInput pull;
  pull.pitch = 0.15;  // a little back pressure, as a pilot holds in a turn
  fly(m, pull, 10.0);
  const double heading = m.state().headingDegrees();
  EXPECT_GT(heading, 30.0) << "right turns towards +z: the heading grows";
  EXPECT_LT(heading, 300.0);
}

TEST(AeroModel, ASlowNoseHighClimbStallsAndDropsTheNose) {
  // Lever closed, the stick held back: the speed bleeds away, the angle of attack passes the
  // stall, the lift goes and the nose drops below the horizon by itself, stick still held; let
  // go, it flies again (recoverable).
  FlightModel m(aero());
  m.reset({0.0, 3000.0, 0.0}, 0.0);
  FlightInput climb;
  climb.throttle = -1.0;  // closes the lever (then the air brake)
  climb.pitch = 0.6;
  bool stalled = false, warned = false, noseDroppedAfterStall = false;
  double highestPitch = -1.0, slowest = 1e9;
  fly(m, climb, 25.0, [&](const FlightModel& f) {
    warned = warned || f.state().stallWarning;
    stalled = stalled || f.state().stalled;
    highestPitch = std::max(highestPitch, degrees(f.pitch()));
    slowest = std::min(slowest, f.state().speed);
    if (stalled && degrees(f.pitch()) < -5.0) noseDroppedAfterStall = true;
  });
  EXPECT_GT(highestPitch, 20.0) << "a climb, nose high";
  EXPECT_TRUE(warned);
  EXPECT_TRUE(stalled);
  EXPECT_LT(slowest, 35.0);
  EXPECT_TRUE(noseDroppedAfterStall);
  FlightInput release;
  release.throttle = 1.0;
  fly(m, release, 12.0);
  EXPECT_FALSE(m.state().stalled) << "recovered";
  EXPECT_GT(m.state().speed, 40.0);
}

TEST(AeroModel, DivingGainsSpeedButNoMoreThanTheHeightGives) {
  // Lever closed, nose pushed 30 degrees down, then released: it gains speed from the height
  // it loses (a trimmed plane then pulls out by itself). With no thrust, drag only takes energy
  // away: the kinetic energy gained is less than the fall's, but most of it.
  FlightModel m(aero());
  m.reset({0.0, 3000.0, 0.0}, 0.0);
  FlightInput push;
  push.pitch = -0.5;
  push.throttle = -1.0;
  for (int i = 0; i < 600 && degrees(m.pitch()) > -30.0; ++i) m.step(push, kStep, kSea);
  ASSERT_LT(degrees(m.pitch()), -30.0);
  ASSERT_EQ(m.state().lever, 0.0);
  const double v0 = m.state().speed, h0 = m.state().position.y;
  fly(m, {}, 4.0);
  const double v1 = m.state().speed, h1 = m.state().position.y;
  EXPECT_GT(v1, v0 + 10.0);
  EXPECT_LT(h1, h0 - 80.0);
  const double g = m.params().aero.gravity, gained = 0.5 * (v1 * v1 - v0 * v0), fallen = g * (h0 - h1);
  EXPECT_LT(gained, fallen) << "no energy from nowhere";
  EXPECT_GT(gained, 0.5 * fallen) << "the fall becomes speed, drag takes a share";
}

TEST(AeroModel, TheLeverStaysWhereItWasLeftAndMoreThrustClimbsOrWithTheAssistSpeedsUp) {
  FlightInput more;
  more.throttle = 1.0;
  FlightInput boost;
  boost.boost = true;
  {
    // Trimmed for its cruise speed, with no assist, a plane given full throttle climbs (the
    // nose rises with the lift of the extra speed) rather than speeding up.
    FlightModel m(aero(false));
    m.reset({0.0, 1000.0, 0.0}, 0.0);
    fly(m, more, 4.0);  // 0.5 a second: all the way
    EXPECT_EQ(m.state().lever, 1.0);
    fly(m, {}, 16.0);
    EXPECT_EQ(m.state().lever, 1.0) << "it stays where it was left";
    EXPECT_EQ(m.state().throttle, 1.0);
    EXPECT_GT(m.state().position.y, 1150.0);
    EXPECT_LT(m.state().speed, 70.0);
  }
  {
    // The assist holds the flight path the stick left (level here): the thrust goes into
    // speed; boost (twice the thrust) goes faster still.
    FlightModel m(aero(true));
    m.reset({0.0, 1000.0, 0.0}, 0.0);
    double lowest = 1e9, highest = -1e9;
    const auto track = [&](const FlightModel& f) {
      lowest = std::min(lowest, f.state().position.y);
      highest = std::max(highest, f.state().position.y);
    };
    fly(m, more, 4.0, track);
    fly(m, {}, 56.0, track);
    const double top = m.state().speed;
    EXPECT_GT(top, 100.0);
    EXPECT_LT(highest - lowest, 40.0);
    fly(m, boost, 60.0, track);
    EXPECT_GT(m.state().speed, 1.2 * top);
    EXPECT_LT(highest - lowest, 60.0);
    EXPECT_TRUE(m.state().boost);
    // S all the way closes the lever; held further, the air brake is out.
    FlightInput less;
    less.throttle = -1.0;
    fly(m, less, 2.5);
    EXPECT_EQ(m.state().lever, 0.0);
    EXPECT_EQ(m.state().throttle, -1.0);
  }
  {
    // A slider (the page's) puts the lever where it is at once, whatever W and S do meanwhile,
    // and it stays there once the slider is no longer used.
    FlightModel m(aero(true));
    m.reset({0.0, 1000.0, 0.0}, 0.0);
    FlightInput slider;
    slider.lever = 0.8;
    slider.throttle = -1.0;
    fly(m, slider, 0.5);
    EXPECT_EQ(m.state().lever, 0.8);
    EXPECT_EQ(m.state().throttle, 0.8);
    fly(m, {}, 5.0);
    EXPECT_EQ(m.state().lever, 0.8);
    EXPECT_GT(m.state().speed, 55.0) << "more than the trim's lever speeds it up";
  }
}

TEST(AeroModel, TheSameFlightAtAnyFrameRate) {
  // The simulation steps at a fixed 120 Hz; FlightModel splits a longer step into sub-steps of
  // at most 1/60 s: steps of 1/120, 1/60 and 1/4 s fly the same path to within 2 m in 2 s.
  FlightModel a(aero()), b(aero());
  a.reset({0.0, 2000.0, 0.0}, 0.3);
  b.reset({0.0, 2000.0, 0.0}, 0.3);
  FlightInput in;
  in.pitch = 0.3;
  in.roll = 0.2;
  FlightModel c(aero());
  c.reset({0.0, 2000.0, 0.0}, 0.3);
  for (int i = 0; i < 240; ++i) a.step(in, 1.0 / 120.0, kSea);
  for (int i = 0; i < 120; ++i) b.step(in, 1.0 / 60.0, kSea);
  for (int i = 0; i < 8; ++i) c.step(in, 0.25, kSea);  // split into sub-steps of 1/60 s
  EXPECT_LT(glm::length(a.state().position - b.state().position), 2.0);
  EXPECT_LT(glm::length(a.state().position - c.state().position), 2.0);
}

TEST(AeroModel, RespawnIsLevelAtCruiseSpeedAndTrimmed) {
  FlightModel m(aero());
  m.reset({0.0, 1000.0, 0.0}, 0.0);
  FlightInput dive;
  dive.pitch = -1.0;
  dive.throttle = 1.0;
  fly(m, dive, 3.0);
  m.respawn(kSea);
  EXPECT_NEAR(m.state().speed, m.params().cruiseSpeed, 1e-9);
  EXPECT_NEAR(m.pitch(), m.state().angleOfAttack, 1e-9) << "level: the nose up by the angle of attack";
  EXPECT_GT(degrees(m.state().angleOfAttack), 0.5);
  EXPECT_LT(degrees(m.state().angleOfAttack), 8.0);
  EXPECT_NEAR(m.verticalSpeed(), 0.0, 1e-9);
  EXPECT_LT(m.state().lever, 0.5);
  EXPECT_EQ(m.state().bodyRate, glm::dvec3(0.0));
}

}  // namespace
}  // namespace sky
