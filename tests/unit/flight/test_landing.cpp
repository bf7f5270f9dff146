// The aero model's wheels (core/flight/flight_model.h): a gentle approach flown by a simple pilot
// lands on the runway and the brakes stop it there; a steep one, a banked one and one beside the
// runway crash; a take-off roll leaves the ground at the speed the lift allows; the rudder steers
// on the ground; the arcade model keeps its crash. All in simulated time at the app's 120 Hz.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/flight/flight_model.h"

namespace sky {
namespace {

constexpr double kStep = 1.0 / 120.0;
constexpr double kField = 100.0;  // metres: the ground's level everywhere
const GroundQuery kGround = [](double, double) { return kField; };
// A runway along +x from -1000 to 1000 m, 30 m wide, levelled ground 60 m beyond it.
const RunwayQuery kRunway = [](double x, double z, RunwayContact& out) {
  if (std::abs(x) > 1060.0 || std::abs(z) > 75.0) return false;
  out = {glm::dvec2(0.0), std::abs(z), std::abs(x) <= 1000.0 && std::abs(z) <= 15.0};
  return true;
};

FlightModel aeroModel() {
  FlightParams p;
  p.model = FlightPreset::Aero;
  FlightModel m(p);
  m.setRunways(kRunway);
  return m;
}

double degrees(double radians) { return radians * 57.29577951308232; }

// A pilot flying towards +x down a path `glide` radians steep at `speed` m/s, flaring to a
// `flare` radian path once the wheels are under 8 m; wings level, on the line z = `line`.
FlightInput pilot(const FlightModel& m, double glide, double flare, double speed, double line = 0.0) {
  const FlightState& s = m.state();
  const double wheels = s.position.y - m.params().gearHeight - kField;
  const double path = std::asin(std::clamp(s.velocity.y / std::max(glm::length(s.velocity), 1.0), -1.0, 1.0));
  const double wanted = wheels < 8.0 ? flare : glide;
  FlightInput in;
  in.pitch = std::clamp(4.0 * (wanted - path) - 0.5 * s.bodyRate.z, -1.0, 1.0);
  in.lever = std::clamp(0.25 + 0.08 * (speed - glm::length(s.velocity)), 0.0, 1.0);
  in.roll = std::clamp(-2.0 * s.roll(), -1.0, 1.0);
  in.yaw = std::clamp(0.002 * (s.position.z - line) + 2.0 * std::sin(s.yaw()), -1.0, 1.0);  // back to the line, heading +x
  return in;
}

// Flies an approach from 3 km out on a `glide` path; true when it touched down (landed or not).
template <class Input>
bool approach(FlightModel& m, double glide, Input input, double line = 0.0, double seconds = 200.0) {
  const double start = -3000.0, aim = -700.0;
  m.reset({start, kField + m.params().gearHeight + (aim - start) * std::tan(-glide), line}, 0.0);
  for (int i = 0; i < static_cast<int>(seconds / kStep); ++i) {
    m.step(input(m), kStep, kGround);
    if (m.state().onGround || m.crashed()) return true;
  }
  return false;
}

TEST(Landing, AGentleApproachLandsOnTheRunwayAndTheBrakesStopIt) {
  FlightModel m = aeroModel();
  ASSERT_TRUE(approach(m, -0.052, [](const FlightModel& f) { return pilot(f, -0.052, -0.008, 36.0); }));
  const Touchdown& t = m.state().touchdown;
  std::printf("touchdown at x %.0f: %.2f m/s down, bank %.2f deg, pitch %.1f deg, %.1f m/s, centreline %.1f m\n",
              m.state().position.x, t.sinkRate, degrees(t.bank), degrees(t.pitch), t.speed, t.centreline);
  ASSERT_FALSE(m.crashed()) << "crashed: " << crashCauseName(m.state().crashCause);
  EXPECT_TRUE(t.landed);
  EXPECT_TRUE(m.state().onGround);
  EXPECT_EQ(m.state().landings, 1);
  EXPECT_LT(t.sinkRate, m.params().maxSinkRate);
  EXPECT_LT(t.centreline, 5.0);
  EXPECT_NEAR(m.state().position.y, kField + m.params().gearHeight, 1e-9) << "not on its wheels";
  // Closed lever, brakes: it stops on the runway and stays on its wheels.
  FlightInput stop;
  stop.lever = 0.0;
  stop.brakes = true;
  for (int i = 0; i < 60 * 120; ++i) m.step(stop, kStep, kGround);
  std::printf("stopped at x %.0f after the brakes\n", m.state().position.x);
  EXPECT_FALSE(m.crashed());
  EXPECT_TRUE(m.state().onGround);
  EXPECT_LT(m.state().speed, 0.01);
  EXPECT_LT(m.state().position.x, 1000.0) << "ran off the end";
  EXPECT_NEAR(m.state().roll(), 0.0, 1e-9);
}

TEST(Landing, TheBrakesShortenTheRoll) {
  const auto rollOut = [](bool brakes) {
    FlightModel m = aeroModel();
    approach(m, -0.052, [](const FlightModel& f) { return pilot(f, -0.052, -0.008, 36.0); });
    const double from = m.state().position.x;
    FlightInput in;
    in.lever = 0.0;
    in.brakes = brakes;
    for (int i = 0; i < 120 * 120 && m.state().speed > 0.0; ++i) m.step(in, kStep, kGround);
    return m.state().position.x - from;
  };
  const double free = rollOut(false), braked = rollOut(true);
  std::printf("roll-out %.0f m rolling, %.0f m braking\n", free, braked);
  EXPECT_LT(braked, 0.5 * free);
  EXPECT_GT(braked, 50.0);
}

TEST(Landing, ASteepBankedOrMissedTouchdownCrashes) {
  {  // 10 degrees down, no flare: far too hard.
    FlightModel m = aeroModel();
    ASSERT_TRUE(approach(m, -0.17, [](const FlightModel& f) { return pilot(f, -0.17, -0.17, 45.0); }));
    EXPECT_TRUE(m.crashed());
    EXPECT_EQ(m.state().crashCause, CrashCause::Landing);
    EXPECT_GT(m.state().touchdown.sinkRate, m.params().maxSinkRate);
    EXPECT_EQ(m.state().landings, 0);
  }
  {  // A gentle path, wings banked 20 degrees.
    FlightModel m = aeroModel();
    ASSERT_TRUE(approach(m, -0.052, [](const FlightModel& f) {
      // Banked in the last 6 m.
      FlightInput in = pilot(f, -0.052, -0.008, 36.0);
      if (f.state().position.y - kField < 6.0) in.roll = std::clamp(3.0 * (0.35 - f.state().roll()), -1.0, 1.0);
      return in;
    }));
    EXPECT_TRUE(m.crashed());
    EXPECT_EQ(m.state().crashCause, CrashCause::Landing);
    EXPECT_GT(m.state().touchdown.bank, m.params().maxTouchdownBank);
  }
  {  // Gently, but 200 m beside the runway: the ground is no runway.
    FlightModel m = aeroModel();
    ASSERT_TRUE(approach(m, -0.052, [](const FlightModel& f) { return pilot(f, -0.052, -0.008, 36.0, 200.0); }, 200.0));
    EXPECT_TRUE(m.crashed());
    EXPECT_EQ(m.state().crashCause, CrashCause::Terrain);
    EXPECT_FALSE(m.state().touchdown.onRunway);
  }
}

TEST(Landing, ATakeOffRollLeavesTheGroundWhenTheLiftCarriesIt) {
  FlightModel m = aeroModel();
  m.park({-950.0, kField, 0.0}, 0.0);
  ASSERT_TRUE(m.state().onGround);
  // Full power; the stick pulled back from 30 m/s.
  double liftOff = -1.0, alpha = 0.0;
  for (int i = 0; i < 120 * 60; ++i) {
    FlightInput in;
    in.lever = 1.0;
    in.pitch = m.state().speed > 30.0 ? 0.4 : 0.0;
    const double speed = m.state().speed;
    const double a = m.state().angleOfAttack;
    m.step(in, kStep, kGround);
    if (!m.state().onGround) {
      liftOff = speed;
      alpha = a;
      break;
    }
  }
  ASSERT_FALSE(m.crashed());
  ASSERT_GT(liftOff, 0.0) << "never left the ground";
  // The model's speed for that angle of attack: where the lift holds the weight.
  const AeroParams& p = m.params().aero;
  const double model = std::sqrt(2.0 * p.mass * p.gravity / (airDensity(p, kField) * p.wingArea * liftCoefficient(p, alpha)));
  std::printf("lift-off at %.1f m/s, %.1f deg angle of attack, x %.0f m; the lift holds the weight from %.1f m/s\n", liftOff,
              degrees(alpha), m.state().position.x, model);
  EXPECT_NEAR(liftOff, model, 0.05 * model);
  EXPECT_LT(m.state().position.x, 1000.0) << "needed more than the runway";
  // And it climbs away, the stick back for two seconds.
  for (int i = 0; i < 120 * 10; ++i) {
    FlightInput in;
    in.lever = 1.0;
    in.pitch = i < 240 ? 0.3 : 0.0;
    m.step(in, kStep, kGround);
  }
  EXPECT_FALSE(m.crashed());
  EXPECT_GT(m.state().position.y, kField + 20.0);
}

TEST(Landing, TheRudderSteersOnTheGround) {
  FlightModel m = aeroModel();
  m.park({-900.0, kField, 0.0}, 0.0);
  FlightInput in;
  in.lever = 0.6;
  for (int i = 0; i < 120 * 8; ++i) m.step(in, kStep, kGround);
  in.lever = 0.0;
  in.yaw = 1.0;
  const double before = m.state().yaw();
  for (int i = 0; i < 120; ++i) m.step(in, kStep, kGround);
  std::printf("at %.1f m/s a second of full right rudder turned it %.1f degrees\n", m.state().speed,
              degrees(m.state().yaw() - before));
  EXPECT_TRUE(m.state().onGround);
  EXPECT_GT(degrees(m.state().yaw() - before), 15.0);
  EXPECT_NEAR(degrees(m.state().yaw() - before), degrees(m.params().steeringRate), 1.0) << "not the full rate above 5 m/s";
}

TEST(Landing, SwitchingToTheArcadeModelOnTheGroundFliesOn) {
  FlightModel m = aeroModel();
  m.park({-900.0, kField, 0.0}, 0.0);
  FlightParams p = m.params();
  p.model = FlightPreset::Classic;
  m.setParams(p);
  EXPECT_FALSE(m.state().onGround) << "the arcade model has no wheels";
  p.model = FlightPreset::Aero;
  m.setParams(p);
  EXPECT_FALSE(m.state().onGround);
  for (int i = 0; i < 120; ++i) m.step({}, kStep, kGround);
  EXPECT_FALSE(m.crashed());
}

TEST(Landing, TheArcadeModelKeepsItsCrash) {
  FlightParams p;
  FlightModel m(p);
  m.setRunways(kRunway);
  m.reset({-500.0, kField + 3.0, 0.0}, 0.0);
  FlightInput down;
  down.pitch = -0.3;
  for (int i = 0; i < 120 * 5 && !m.crashed(); ++i) m.step(down, kStep, kGround);
  EXPECT_TRUE(m.crashed());
  EXPECT_EQ(m.state().crashCause, CrashCause::Terrain);
  EXPECT_EQ(m.state().landings, 0);
}

}  // namespace
}  // namespace sky
