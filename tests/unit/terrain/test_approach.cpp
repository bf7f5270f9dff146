// The pilot HUD's landing hint (core/terrain/approach.h): the end of the runway flown most nearly
// along the heading, the distances to its threshold and its centre line, the height against the
// 3 degree glide path, and a turn that brings the plane onto the line.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math/units.h"
#include "core/terrain/approach.h"

namespace sky {
namespace {

// Runway 09/27: 1500 m east-west, its middle at (1000, 2000), 100 m up.
Airfield eastWest() {
  Airfield f;
  f.centre = {1000.0, 2000.0};
  f.along = {1.0, 0.0};  // east: heading 090
  f.headingDegrees = 90;
  f.length = 1500.0;
  f.elevation = 100.0;
  return f;
}

const double kSlope = std::tan(kGlidePathDegrees / kDegreesPerRadian);
constexpr double kThreshold09 = 1000.0 - 750.0;  // x of the west end, where a landing on 09 touches down

TEST(Approach, OnTheGlidePathAlongTheCentreLineNeedsNothing) {
  const Approach a = approachTo(eastWest(), {kThreshold09 - 5000.0, 100.0 + 5000.0 * kSlope, 2000.0}, 90.0);
  EXPECT_EQ(a.runwayNumber, 9);
  EXPECT_NEAR(a.toThreshold, 5000.0, 1e-9);
  EXPECT_NEAR(a.distance, 5000.0, 1e-9);
  EXPECT_NEAR(a.offCentreline, 0.0, 1e-9);
  EXPECT_NEAR(a.aboveGlidePath, 0.0, 1e-9);
  EXPECT_NEAR(a.turnDegrees, 0.0, 1e-9);
}

TEST(Approach, SaysHowHighAndWhichWayToTurn) {
  // 600 m south of the line (right of it, landing east) and 200 m high: turn left, come down.
  const Approach a = approachTo(eastWest(), {kThreshold09 - 4000.0, 300.0 + 4000.0 * kSlope, 2600.0}, 90.0);
  EXPECT_EQ(a.runwayNumber, 9);
  EXPECT_NEAR(a.offCentreline, 600.0, 1e-9);
  EXPECT_NEAR(a.aboveGlidePath, 200.0, 1e-9);
  EXPECT_LT(a.turnDegrees, -5.0);
  EXPECT_GT(a.turnDegrees, -45.0);  // onto the line, not straight at the threshold
  // North of it the turn is to the right, as large.
  const Approach b = approachTo(eastWest(), {kThreshold09 - 4000.0, 300.0 + 4000.0 * kSlope, 1400.0}, 90.0);
  EXPECT_NEAR(b.offCentreline, -600.0, 1e-9);
  EXPECT_NEAR(b.turnDegrees, -a.turnDegrees, 1e-9);
}

TEST(Approach, LandsOnTheEndNearerTheHeading) {
  // Flying west past the east end: runway 27, whose threshold is the east end, straight ahead.
  const Approach west = approachTo(eastWest(), {4000.0, 400.0, 2000.0}, 280.0);
  EXPECT_EQ(west.runwayNumber, 27);
  EXPECT_NEAR(west.toThreshold, 4000.0 - 1750.0, 1e-9);
  EXPECT_NEAR(west.turnDegrees, -10.0, 1e-9);
  // West of the whole runway, still flying west: the threshold of 27 is behind, turn about.
  const Approach behind = approachTo(eastWest(), {-3000.0, 400.0, 2000.0}, 270.0);
  EXPECT_EQ(behind.runwayNumber, 27);
  EXPECT_LT(behind.toThreshold, 0.0);
  EXPECT_NEAR(std::abs(behind.turnDegrees), 180.0, 1e-9);
  EXPECT_NEAR(behind.aboveGlidePath, 300.0, 1e-9);  // no path to be under: the height over the field
}

TEST(Approach, NumbersTheEndsByTheirCompassHeadings) {
  Airfield f = eastWest();
  f.along = {0.0, -1.0};  // north: the runway 18/36 whose lower number's heading is 000
  f.headingDegrees = 0;
  EXPECT_EQ(approachTo(f, {1000.0, 500.0, 9000.0}, 5.0).runwayNumber, 36);
  EXPECT_EQ(approachTo(f, {1000.0, 500.0, -9000.0}, 175.0).runwayNumber, 18);
}

}  // namespace
}  // namespace sky
