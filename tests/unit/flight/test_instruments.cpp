// The cockpit's instruments in view fractions: level, the horizon runs through the middle and
// the flight-path marker sits on the nose; pitched up, the horizon drops by tan(pitch) of the
// half view; banked, it tilts by the bank; the marker follows the velocity. The panel's dials
// read the flight's figures.
#include <gtest/gtest.h>

#include <cmath>

#include "core/flight/flight_instruments.h"
#include "core/flight/flight_model.h"  // orientationFromAngles
#include "core/math/units.h"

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

namespace sky {
namespace {

TEST(CockpitPanel, TheDialsReadTheFlightsFigures) {
  const PanelDials idle = panelDials(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(idle.airspeed, 0.0);
  EXPECT_NEAR(idle.verticalSpeed, -90.0 * kDeg, 1e-12);  // level: 9 o'clock
  EXPECT_EQ(idle.compassDegrees, 90.0);                  // the view's heading 0 is east
  const PanelDials d = panelDials(50.0, 1250.0, 10.0, 90.0, 20.0, 30.0);
  EXPECT_NEAR(d.airspeed, 150.0 * kDeg, 1e-12);          // half of the 300 degrees at 100 m/s
  EXPECT_NEAR(d.altitudeHundreds, 0.25 * 2.0 * kPi, 1e-9);  // 250 m past the thousand: a quarter turn
  EXPECT_NEAR(d.altitudeThousands, 0.125 * 2.0 * kPi, 1e-9);
  EXPECT_NEAR(d.verticalSpeed, 80.0 * kDeg, 1e-12);      // climbing turns it up and over
  EXPECT_EQ(d.compassDegrees, 180.0);                    // south
  EXPECT_NEAR(d.horizonRoll, 30.0 * kDeg, 1e-12);
  EXPECT_NEAR(d.horizonDrop, 0.5, 1e-12);                // nose up: the horizon below the centre
  // Off the dials' ends they stop at the last mark.
  const PanelDials wild = panelDials(400.0, -50.0, -30.0, -90.0, -80.0, 0.0);
  EXPECT_NEAR(wild.airspeed, 300.0 * kDeg, 1e-12);
  EXPECT_EQ(wild.altitudeHundreds, 0.0);
  EXPECT_NEAR(wild.verticalSpeed, -260.0 * kDeg, 1e-12);
  EXPECT_EQ(wild.compassDegrees, 0.0);                   // north
  EXPECT_EQ(wild.horizonDrop, -0.9);
}

}  // namespace
}  // namespace sky
