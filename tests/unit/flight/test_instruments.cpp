// The cockpit's instruments in view fractions: level, the horizon runs through the middle and
// the flight-path marker sits on the nose; pitched up, the horizon drops by tan(pitch) of the
// half view; banked, it tilts by the bank; the marker follows the velocity.
#include <gtest/gtest.h>

#include <cmath>

#include "core/flight/flight_instruments.h"
#include "core/flight/flight_model.h"  // orientationFromAngles

namespace sky {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Camera cameraAt(double yaw, double pitch, double roll) {
  const glm::dquat q = orientationFromAngles(yaw, pitch, roll);
  Camera c;
  c.lookAlong(q * glm::dvec3(1, 0, 0), q * glm::dvec3(0, 1, 0));
  c.fovY = static_cast<float>(60.0 * kDeg);
  c.aspect = 16.0f / 9.0f;
  return c;
}

const LadderRung& rung(const CockpitInstruments& in, int degrees) {
  for (const LadderRung& r : in.ladder) {
    if (r.degrees == degrees) return r;
  }
  ADD_FAILURE() << "no rung at " << degrees;
  static const LadderRung none{};
  return none;
}

TEST(CockpitInstruments, LevelTheHorizonCrossesTheMiddleAndTheMarkerSitsOnTheNose) {
  const Camera c = cameraAt(0.7, 0.0, 0.0);
  const CockpitInstruments in = cockpitInstruments(c, 50.0 * c.front);
  const LadderRung& horizon = rung(in, 0);
  EXPECT_NEAR(horizon.from.y, 0.5, 1e-9);
  EXPECT_NEAR(horizon.to.y, 0.5, 1e-9);
  EXPECT_LT(horizon.from.x, 0.0) << "it runs off both sides of the view";
  EXPECT_GT(horizon.to.x, 1.0);
  ASSERT_TRUE(in.flightPath);
  EXPECT_NEAR(in.flightPath->x, 0.5, 1e-9);
  EXPECT_NEAR(in.flightPath->y, 0.5, 1e-9);
  EXPECT_LT(rung(in, 10).from.y, 0.5) << "+10 is above the horizon (y grows downwards)";
  EXPECT_GT(rung(in, -10).from.y, 0.5);
}

TEST(CockpitInstruments, PitchedUpTheHorizonDropsAndTheMarkerShowsTheClimb) {
  const double pitch = 10.0 * kDeg;
  const Camera c = cameraAt(0.0, pitch, 0.0);
  // Flying level with the nose up by the angle of attack: the marker is on the horizon.
  const CockpitInstruments in = cockpitInstruments(c, glm::dvec3(60.0, 0.0, 0.0));
  const double drop = 0.5 * std::tan(pitch) / std::tan(30.0 * kDeg);
  EXPECT_NEAR(0.5 * (rung(in, 0).from.y + rung(in, 0).to.y), 0.5 + drop, 1e-6);
  ASSERT_TRUE(in.flightPath);
  EXPECT_NEAR(in.flightPath->y, 0.5 + drop, 1e-6);
  EXPECT_NEAR(rung(in, 10).from.y, 0.5, 1e-3) << "the +10 rung is on the nose";
}

TEST(CockpitInstruments, BankedTheHorizonTiltsTheOtherWay) {
  const double bank = 30.0 * kDeg;  // right wing down
  const Camera c = cameraAt(0.0, 0.0, bank);
  const CockpitInstruments in = cockpitInstruments(c, 50.0 * c.front);
  const LadderRung& h = rung(in, 0);
  // In fractions y runs down and x across the wider side: undo the aspect for the angle.
  const double dy = -(h.to.y - h.from.y), dx = (h.to.x - h.from.x) * c.aspect;
  EXPECT_NEAR(std::atan2(dy, dx), bank, 1e-6) << "the right wing down: the horizon rises to the right";
}

TEST(CockpitInstruments, NothingBehindTheCamera) {
  const Camera c = cameraAt(0.0, 0.0, 0.0);
  EXPECT_FALSE(projectDirection(c, -c.front));
  const CockpitInstruments in = cockpitInstruments(c, -40.0 * c.front);
  EXPECT_FALSE(in.flightPath) << "sliding backwards: no marker";
  const CockpitInstruments still = cockpitInstruments(c, glm::dvec3(0.0));
  EXPECT_FALSE(still.flightPath);
}

}  // namespace
}  // namespace sky
