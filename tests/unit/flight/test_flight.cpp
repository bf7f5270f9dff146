#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/flight/fixed_step.h"
#include "core/flight/flight_model.h"
#include "core/terrain/terrain.h"  // the continents' ranges, for the respawn

namespace sky {
namespace {

constexpr double kPi = 3.14159265358979323846;

double deg(double degrees) { return degrees * kPi / 180.0; }

// Low rolling hills, everywhere far below the test flights.
const GroundQuery kLowland = [](double x, double z) {
  return 20.0 + 5.0 * std::sin(x * 0.01) * std::cos(z * 0.01);
};

// A cone 300 m tall centred on (500, 0), 400 m in radius, on a 10 m plain.
const GroundQuery kMountain = [](double x, double z) {
  const double r = std::hypot(x - 500.0, z);
  return r < 400.0 ? 10.0 + 300.0 * (1.0 - r / 400.0) : 10.0;
};

// Flies `seconds` in fixed steps of dt.
void fly(FlightModel& model, const FlightInput& input, double seconds, double dt,
         const GroundQuery& ground = kLowland) {
  const int steps = static_cast<int>(std::round(seconds / dt));
  for (int i = 0; i < steps; ++i) model.step(input, dt, ground);
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

FlightModel levelAt(double height, double heading = 0.0) {
  FlightModel model;
  model.reset({0.0, height, 0.0}, heading);
  return model;
}

// --- Orientation and the front vector from yaw and pitch --------------------------------------

TEST(FlightOrientation, FrontMatchesDesignFormula) {
  const double angles[][2] = {{0, 0}, {90, 0}, {200, 30}, {-45, -60}, {135, 80}};
  for (const auto& a : angles) {
    const double yaw = deg(a[0]);
    const double pitch = deg(a[1]);
    FlightState state;
    state.orientation = orientationFromAngles(yaw, pitch, deg(25));  // roll must not matter
    const glm::dvec3 expected(std::cos(pitch) * std::cos(yaw), std::sin(pitch),
                              std::cos(pitch) * std::sin(yaw));
    expectNear(state.front(), expected, 1e-12);
  }
}

TEST(FlightOrientation, AxesAtZeroAndNinetyDegrees) {
  FlightState state;
  state.orientation = orientationFromAngles(0.0, 0.0, 0.0);
  expectNear(state.front(), {1, 0, 0}, 1e-12);
  expectNear(state.up(), {0, 1, 0}, 1e-12);
  expectNear(state.right(), {0, 0, 1}, 1e-12);
  state.orientation = orientationFromAngles(deg(90), 0.0, 0.0);
  expectNear(state.front(), {0, 0, 1}, 1e-12);
  expectNear(state.right(), {-1, 0, 0}, 1e-12);
}

TEST(FlightOrientation, AnglesRoundTripAndHeadingWraps) {
  FlightState state;
  state.orientation = orientationFromAngles(deg(-100), deg(20), deg(35));
  EXPECT_NEAR(state.yaw(), deg(-100), 1e-12);
  EXPECT_NEAR(state.pitch(), deg(20), 1e-12);
  EXPECT_NEAR(state.roll(), deg(35), 1e-12);
  EXPECT_NEAR(state.headingDegrees(), 260.0, 1e-9);

  state.orientation = orientationFromAngles(0.0, 0.0, deg(-50));  // left wing down
  EXPECT_NEAR(state.roll(), deg(-50), 1e-12);
  EXPECT_NEAR(state.headingDegrees(), 0.0, 1e-9);
}

// --- Speed -------------------------------------------------------------------------------

TEST(FlightSpeed, ThrustRaisesSpeedUpToTopSpeed) {
  FlightModel model = levelAt(500);
  const double start = model.state().speed;
  fly(model, {1.0, 0, 0, 0, false}, 2.0, 1.0 / 120);
  EXPECT_GT(model.state().speed, start + 10.0);
  EXPECT_DOUBLE_EQ(model.state().throttle, 1.0);
  fly(model, {1.0, 0, 0, 0, false}, 100.0, 1.0 / 120);
  EXPECT_NEAR(model.state().speed, model.params().topSpeed, 0.1);
  EXPECT_LE(model.state().speed, model.params().topSpeed);
}

TEST(FlightSpeed, ReleasedThrottleDecaysPerSecondNotPerFrame) {
  const FlightParams params;
  const double k = params.dragPerSecond();
  for (double dt : {1.0 / 30, 1.0 / 60, 1.0 / 144}) {
    FlightModel model = levelAt(500);
    fly(model, {1.0, 0, 0, 0, false}, 120.0, 1.0 / 120);  // settle at top speed
    const double v0 = model.state().speed;
    fly(model, FlightInput{}, 1.0, dt);
    EXPECT_NEAR(model.state().speed, v0 * std::exp(-k), 1e-6) << "dt " << dt;
  }
}

TEST(FlightSpeed, NeverSlowerThanMinimumAndBrakeIsStrongerThanCoasting) {
  FlightModel coasting = levelAt(500);
  FlightModel braking = levelAt(500);
  fly(coasting, FlightInput{}, 1.0, 1.0 / 120);
  fly(braking, {-1.0, 0, 0, 0, false}, 1.0, 1.0 / 120);
  EXPECT_LT(braking.state().speed, coasting.state().speed);
  fly(braking, {-1.0, 0, 0, 0, false}, 60.0, 1.0 / 120);
  EXPECT_DOUBLE_EQ(braking.state().speed, braking.params().minSpeed);
}

TEST(FlightSpeed, BoostDoublesTopSpeed) {
  FlightModel normal = levelAt(500);
  FlightModel boosted = levelAt(500);
  fly(normal, {1.0, 0, 0, 0, false}, 150.0, 1.0 / 60);
  fly(boosted, {1.0, 0, 0, 0, true}, 150.0, 1.0 / 60);
  const FlightParams& p = normal.params();
  EXPECT_NEAR(normal.state().speed, p.topSpeed, 0.1);
  EXPECT_NEAR(boosted.state().speed, p.topSpeed * p.boostMultiplier, 0.2);
  EXPECT_TRUE(boosted.state().boost);
  // Letting go of boost at full throttle settles back at the normal top speed.
  fly(boosted, {1.0, 0, 0, 0, false}, 150.0, 1.0 / 60);
  EXPECT_NEAR(boosted.state().speed, p.topSpeed, 0.2);
}

TEST(FlightSpeed, StraightFlightDistanceIndependentOfStepSize) {
  FlightModel coarse = levelAt(500);
  FlightModel fine = levelAt(500);
  fly(coarse, {1.0, 0, 0, 0, false}, 10.0, 1.0 / 30);
  fly(fine, {1.0, 0, 0, 0, false}, 10.0, 1.0 / 144);
  expectNear(coarse.state().position, fine.state().position, 1e-6);
  EXPECT_NEAR(coarse.state().speed, fine.state().speed, 1e-9);
}

// --- Steering ----------------------------------------------------------------------------

TEST(FlightSteering, YawInputTurnsRightAndLeft) {
  FlightModel right = levelAt(500, deg(10));
  FlightModel left = levelAt(500, deg(10));
  fly(right, {0, 1.0, 0, 0, false}, 1.0, 1.0 / 120);
  fly(left, {0, -1.0, 0, 0, false}, 1.0, 1.0 / 120);
  const double rate = glm::degrees(right.params().yawRate);
  EXPECT_NEAR(right.state().headingDegrees(), 10.0 + rate, 1e-6);
  EXPECT_NEAR(left.state().headingDegrees(), 360.0 + 10.0 - rate, 1e-6);  // wrapped
  EXPECT_NEAR(right.roll(), 0.0, 1e-9);                                   // flat yaw does not bank
}

TEST(FlightSteering, BankingAloneTurnsThePlane) {
  FlightModel model = levelAt(500);
  fly(model, {0, 0, 0, 1.0, false}, 0.5, 1.0 / 120);  // roll right to 60 degrees
  EXPECT_NEAR(glm::degrees(model.roll()), 60.0, 1.0);
  const double headingBanked = model.state().headingDegrees();
  fly(model, FlightInput{}, 3.0, 1.0 / 120);  // hands off: the bank keeps turning it
  const double turned = model.state().headingDegrees() - headingBanked;
  const double expected = glm::degrees(model.params().bankTurnRate) * std::sin(deg(60)) * 3.0;
  EXPECT_NEAR(turned, expected, 1.0);
  EXPECT_NEAR(glm::degrees(model.roll()), 60.0, 1.0);

  FlightModel leftBank = levelAt(500);
  fly(leftBank, {0, 0, 0, -1.0, false}, 0.5, 1.0 / 120);
  fly(leftBank, FlightInput{}, 3.0, 1.0 / 120);
  EXPECT_GT(leftBank.state().headingDegrees(), 180.0);  // turned left past 0
}

TEST(FlightSteering, PitchUpClimbs) {
  FlightModel model = levelAt(500);
  fly(model, {0, 0, 1.0, 0, false}, 0.5, 1.0 / 120);
  EXPECT_GT(model.verticalSpeed(), 10.0);
  EXPECT_GT(model.state().position.y, 500.0);
}

TEST(FlightSteering, GarbageInputIsIgnored) {
  FlightModel model = levelAt(500);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fly(model, {nan, nan, 5.0, -nan, false}, 1.0, 1.0 / 120);
  model.step(FlightInput{}, nan, kLowland);
  model.step(FlightInput{}, -1.0, kLowland);
  EXPECT_TRUE(std::isfinite(model.state().position.x));
  EXPECT_NEAR(glm::degrees(model.pitch()), 60.0, 1e-6);  // pitch 5 clamped to full rate
}

// --- Fixed stepping ----------------------------------------------------------------------

TEST(FixedStep, SameStateAtAnyFrameRate) {
  const FlightInput input{1.0, 0.3, 0.1, 0.2, false};  // a climbing, banking, turning mess
  FlightState results[3];
  const double fps[3] = {30.0, 60.0, 144.0};
  for (int r = 0; r < 3; ++r) {
    FlightModel model = levelAt(2000);
    FixedStepper stepper;
    FlightState previous = model.state();
    int steps = 0;
    const int frames = static_cast<int>(std::round(10.0 * fps[r]));
    for (int f = 0; f < frames; ++f) {
      for (int n = stepper.advance(1.0 / fps[r]); n > 0; --n, ++steps) {
        previous = model.state();
        model.step(input, stepper.step(), kLowland);
      }
    }
    EXPECT_EQ(steps, 1200) << fps[r] << " fps";
    results[r] = interpolate(previous, model.state(), stepper.alpha());
    ASSERT_FALSE(results[r].crashed);
  }
  for (int r = 1; r < 3; ++r) {
    expectNear(results[r].position, results[0].position, 0.5);  // metres
    EXPECT_NEAR(results[r].headingDegrees(), results[0].headingDegrees(), 0.1);
    EXPECT_NEAR(results[r].speed, results[0].speed, 0.01);
  }
}

TEST(FixedStep, StepAloneIsConsistentAcrossCallSizes) {
  // Without the stepper, step() sub-steps long calls itself: 30 and 144 calls per second
  // differ only by the integration error of the curved path (measured: 0.29 m).
  const FlightInput input{1.0, 0.3, 0.1, 0.2, false};
  FlightModel coarse = levelAt(2000);
  FlightModel fine = levelAt(2000);
  fly(coarse, input, 10.0, 1.0 / 30);
  fly(fine, input, 10.0, 1.0 / 144);
  ASSERT_FALSE(coarse.crashed());
  EXPECT_LT(glm::length(coarse.state().position - fine.state().position), 0.5);
  EXPECT_NEAR(coarse.state().headingDegrees(), fine.state().headingDegrees(), 0.5);
}

TEST(FixedStep, IgnoresInvalidFramesAndKeepsTheRemainder) {
  FixedStepper stepper(120.0);
  EXPECT_EQ(stepper.advance(-1.0), 0);
  EXPECT_EQ(stepper.advance(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(stepper.advance(0.25), 30);
  EXPECT_NEAR(stepper.alpha(), 0.0, 1e-6);
  EXPECT_EQ(stepper.advance(1.0 / 240), 0);
  EXPECT_NEAR(stepper.alpha(), 0.5, 1e-9);
  EXPECT_EQ(stepper.advance(1.0 / 240), 1);
}

TEST(FixedStep, InterpolateBlendsPositionAndOrientation) {
  FlightState a;
  FlightState b;
  b.position = {10.0, 20.0, -30.0};
  b.orientation = orientationFromAngles(deg(90), 0.0, 0.0);
  const FlightState half = interpolate(a, b, 0.5);
  expectNear(half.position, {5.0, 10.0, -15.0}, 1e-12);
  EXPECT_NEAR(half.headingDegrees(), 45.0, 1e-9);
}

// --- Crash and respawn -------------------------------------------------------------------

// Flies until the plane crashes (or `seconds` pass), checking it is never below the surface.
void flyUntilCrash(FlightModel& model, const FlightInput& input, const GroundQuery& ground,
                   double seconds, double dt) {
  for (double t = 0.0; t < seconds && !model.crashed(); t += dt) {
    model.step(input, dt, ground);
    const glm::dvec3 p = model.state().position;
    ASSERT_GE(p.y, surfaceHeight(ground, p.x, p.z));
  }
}

TEST(FlightCrash, HitsMountainAndRestsOnItsSurface) {
  FlightModel model = levelAt(100);
  flyUntilCrash(model, {1.0, 0, 0, 0, false}, kMountain, 20.0, 1.0 / 120);
  ASSERT_TRUE(model.crashed());
  const glm::dvec3 p = model.state().position;
  EXPECT_DOUBLE_EQ(p.y, kMountain(p.x, p.z));
  EXPECT_LT(p.x, 500.0);  // on the near slope
  EXPECT_GT(p.x, 100.0);
  EXPECT_EQ(model.state().speed, 0.0);
  EXPECT_EQ(model.state().crashCause, CrashCause::Terrain);
  EXPECT_STREQ(crashCauseName(model.state().crashCause), "terrain");
}

TEST(FlightCrash, FastPlaneDoesNotTunnelThroughThinRidge) {
  // A ridge 200 m tall and 3 m across at its foot, at x = 302, where no 4 m sub-step ends.
  const GroundQuery ridge = [](double x, double) {
    return std::max(0.0, 200.0 * (1.0 - std::abs(x - 302.0) / 1.5));
  };
  FlightParams params;
  params.cruiseSpeed = 240.0;           // start at boost speed: 4 m per 1/60 s sub-step
  for (double dt : {1.0 / 30, 0.25}) {  // 8 m and 60 m per call
    FlightModel model(params);
    model.reset({0.0, 50.0, 0.0}, 0.0);
    flyUntilCrash(model, {1.0, 0, 0, 0, true}, ridge, 3.0, dt);
    ASSERT_TRUE(model.crashed()) << "dt " << dt;
    EXPECT_NEAR(model.state().position.x, 302.0, 1.5);
  }
}

TEST(FlightCrash, TouchingWaterIsACrash) {
  const GroundQuery seabed = [](double, double) { return -50.0; };
  FlightModel model;
  model.reset({0.0, 20.0, 0.0}, 0.0);
  flyUntilCrash(model, {0, 0, -1.0, 0, false}, seabed, 10.0, 1.0 / 120);
  ASSERT_TRUE(model.crashed());
  EXPECT_DOUBLE_EQ(model.state().position.y, kSeaLevel);
  EXPECT_EQ(model.state().crashCause, CrashCause::Sea);
}

TEST(FlightCrash, InputsIgnoredWhileCrashed) {
  FlightModel model = levelAt(100);
  flyUntilCrash(model, {1.0, 0, 0, 0, false}, kMountain, 20.0, 1.0 / 120);
  ASSERT_TRUE(model.crashed());
  const FlightState wreck = model.state();
  fly(model, {1.0, 1.0, 1.0, 1.0, true}, 1.0, 1.0 / 120, kMountain);
  ASSERT_TRUE(model.crashed());
  EXPECT_EQ(model.state().position, wreck.position);
  EXPECT_EQ(model.state().orientation, wreck.orientation);
  EXPECT_EQ(model.state().speed, 0.0);
  EXPECT_FALSE(model.state().boost);
}

TEST(FlightCrash, RespawnsAboveGroundAfterDelay) {
  FlightModel model = levelAt(100);
  flyUntilCrash(model, {1.0, 0, 0, 0, false}, kMountain, 20.0, 1.0 / 120);
  ASSERT_TRUE(model.crashed());
  const glm::dvec3 wreck = model.state().position;
  fly(model, FlightInput{}, 1.9, 1.0 / 120, kMountain);
  EXPECT_TRUE(model.crashed());
  EXPECT_NEAR(model.state().timeSinceCrash, 1.9, 1e-6);
  double waited = 1.9;
  while (model.crashed() && waited < 3.0) {
    model.step(FlightInput{}, 1.0 / 120, kMountain);
    waited += 1.0 / 120;
  }
  ASSERT_FALSE(model.crashed());
  EXPECT_NEAR(waited, model.params().respawnDelay, 1.0 / 120 + 1e-9);

  const FlightState& s = model.state();
  EXPECT_GE(s.position.y, kMountain(s.position.x, s.position.z) + model.params().respawnClearance);
  EXPECT_DOUBLE_EQ(s.position.x, wreck.x);
  EXPECT_DOUBLE_EQ(s.position.z, wreck.z);
  EXPECT_NEAR(s.pitch(), 0.0, 1e-9);
  EXPECT_NEAR(s.roll(), 0.0, 1e-9);
  EXPECT_NEAR(s.headingDegrees(), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.speed, model.params().cruiseSpeed);

  // The terrain ahead was accounted for: flying on level does not hit the mountain again.
  flyUntilCrash(model, FlightInput{}, kMountain, 4.0, 1.0 / 120);
  EXPECT_FALSE(model.crashed());
}

TEST(FlightCrash, RespawnKeyWorksAtOnce) {
  FlightModel model = levelAt(100);
  flyUntilCrash(model, {1.0, 0, 0, 0, false}, kMountain, 20.0, 1.0 / 120);
  ASSERT_TRUE(model.crashed());
  const glm::dvec3 wreck = model.state().position;
  model.respawn(kMountain);
  ASSERT_FALSE(model.crashed());
  EXPECT_DOUBLE_EQ(model.state().position.x, wreck.x);
  EXPECT_DOUBLE_EQ(model.state().position.z, wreck.z);
  EXPECT_GE(model.state().position.y, wreck.y + model.params().respawnClearance);
}

// The continents' ranges (slopes up to about 45 degrees, peaks 2 to 4 km): a respawn anywhere in
// them, on a flank, a crest or a valley floor, facing any way, leaves the plane in clear air for
// kClearSeconds of level cruise. The ranges are found by the height function itself (the highest
// points of a 200 km square), so the test follows the terrain if its design changes.
// The eroded ranges (the default world) too, six of them: their gullies' walls are steeper still.
void respawnsInTheMountains(bool erosion) {
  constexpr double kClearSeconds = 10.0;
  TerrainParams params;
  params.preset = TerrainPreset::Continents;
  params.erosion = erosion;
  const Terrain terrain(1, params);
  const GroundQuery ground = [&](double x, double z) { return terrain.heightAt(x, z); };

  std::vector<glm::dvec3> peaks;  // the highest point of each 20 km square, where it is a mountain
  for (double cz = -100000.0; cz < 100000.0; cz += 20000.0) {
    for (double cx = -100000.0; cx < 100000.0; cx += 20000.0) {
      glm::dvec3 top(cx, -1e9, cz);
      for (double z = cz; z < cz + 20000.0; z += 2000.0) {
        for (double x = cx; x < cx + 20000.0; x += 2000.0) {
          const double h = terrain.heightAt(x, z);
          if (h > top.y) top = {x, h, z};
        }
      }
      if (top.y > 1500.0) peaks.push_back(top);
    }
  }
  ASSERT_GE(peaks.size(), 4u) << "too few ranges in the 200 km square to test";
  if (erosion && peaks.size() > 6) peaks.resize(6);  // its heights cost more: six ranges
  const FlightInput cruise{FlightParams{}.cruiseSpeed / FlightParams{}.topSpeed, 0, 0, 0, false};
  int flights = 0, crashes = 0;
  for (const glm::dvec3& peak : peaks) {
    for (int j = -1; j <= 1; ++j) {  // 1.2 km squares around the peaks: flanks, crests and valleys
      for (int i = -1; i <= 1; ++i) {
        for (int h = 0; h < 4; ++h) {
          const double x = peak.x + 600.0 * i, z = peak.z + 600.0 * j, heading = deg(45.0 + 90.0 * h);
          FlightModel model;
          model.reset({x, terrain.heightAt(x, z), z}, heading);
          model.respawn(ground);
          const glm::dvec3 from = model.state().position;
          flyUntilCrash(model, cruise, ground, kClearSeconds, 1.0 / 60);
          ++flights;
          if (model.crashed()) {
            ++crashes;
            ADD_FAILURE() << "respawned at (" << from.x << ", " << from.y << ", " << from.z << ") heading "
                          << 45 + 90 * h << " deg, crashed at x " << model.state().position.x << ", z "
                          << model.state().position.z;
          }
        }
      }
    }
  }
  EXPECT_EQ(crashes, 0) << crashes << " of " << flights << " respawns in " << peaks.size() << " ranges crashed"
                         << (erosion ? ", eroded" : "");
}

TEST(FlightCrash, RespawnInTheMountainsLeavesClearAirAhead) { respawnsInTheMountains(false); }

TEST(FlightCrash, RespawnInTheErodedMountainsLeavesClearAirAhead) { respawnsInTheMountains(true); }

TEST(FlightFarAway, StaysPreciseAHundredMillionMetresOut) {
  FlightModel model;
  model.reset({1e8, 500.0, -1e8}, 0.0);
  FlightModel near = levelAt(500);
  fly(model, {1.0, 0, 0, 0, false}, 10.0, 1.0 / 120);
  fly(near, {1.0, 0, 0, 0, false}, 10.0, 1.0 / 120);
  EXPECT_NEAR(model.state().position.x - 1e8, near.state().position.x, 1e-4);
  EXPECT_NEAR(model.state().position.z + 1e8, near.state().position.z, 1e-4);
}

}  // namespace
}  // namespace sky
