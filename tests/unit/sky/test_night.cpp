// The night: the moon's place and phase from its age, the light that leads the scene through the
// dusk, the stars' turning frame, and the eye's adaptation that keeps the dusk and the night
// readable while the day stays as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/math/units.h"
#include "core/sky/air_tables.h"
#include "core/sky/night.h"

namespace sky {
namespace {

const Atmosphere& air() {
  static const Atmosphere a;
  return a;
}

double degreesBetween(const glm::vec3& a, const glm::vec3& b) {
  return std::acos(std::clamp(static_cast<double>(glm::dot(a, b)), -1.0, 1.0)) * kDegreesPerRadian;
}

double elevationDegrees(const glm::vec3& d) { return std::asin(static_cast<double>(d.y)) * kDegreesPerRadian; }

float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

TEST(Night, TheMoonsPhaseAndPlaceFollowItsAge) {
  for (double hours : {1.0, 9.0, 15.5, 22.0}) {
    const glm::vec3 sun = sunPath(hours);
    const Moon fresh = moonAt(hours, 0.0), quarter = moonAt(hours, kSynodicMonth / 4.0), full = moonAt(hours, kSynodicMonth / 2.0);
    EXPECT_LT(degreesBetween(fresh.direction, sun), 0.5) << hours;  // the new moon stands by the sun
    EXPECT_NEAR(degreesBetween(quarter.direction, sun), 90.0, 5.0) << hours;
    EXPECT_GT(degreesBetween(full.direction, sun), 179.0) << hours;  // the full moon faces it
    EXPECT_NEAR(fresh.illuminated, 0.0f, 1e-6f);
    EXPECT_NEAR(quarter.illuminated, 0.5f, 1e-3f);
    EXPECT_NEAR(full.illuminated, 1.0f, 1e-6f);
  }
  // A month on, the same moon.
  EXPECT_LT(degreesBetween(moonAt(23.0, 10.0).direction, moonAt(23.0, 10.0 + kSynodicMonth).direction), 1e-3);
}

TEST(Night, ASpringHalfMoonStandsOverTheLandAtMidnightAndSetsAfter) {
  // The waxing half moon rides north of the sun's path: still up at midnight, gone by 2:00.
  const Moon midnight = moonAt(0.0, 7.4), late = moonAt(2.0, 7.4);
  EXPECT_GT(elevationDegrees(midnight.direction), 5.0);
  EXPECT_GT(luminance(midnight.light), 0.0f);
  EXPECT_LT(elevationDegrees(late.direction), 0.0);
  EXPECT_EQ(luminance(late.light), 0.0f);
  // It crosses the sky from east to west, as the sun does.
  EXPECT_GT(moonAt(20.0, 7.4).direction.x, moonAt(23.0, 7.4).direction.x);
  // The fuller the moon, the brighter its light, at one height.
  const Moon half = moonAt(12.0 + 6.0, kSynodicMonth / 4.0), full = moonAt(12.0 + 12.0, kSynodicMonth / 2.0);
  ASSERT_GT(half.direction.y, 0.15f);
  ASSERT_GT(full.direction.y, 0.15f);
  EXPECT_GT(luminance(full.light), luminance(half.light));
}

TEST(Night, TheSunLeadsByDayTheMoonAtNightAndTheDuskHasNoJump) {
  const Moon moon = moonAt(0.0, kDefaultMoonAge);
  const KeyLight noon = keyLight(skyAt(12.0), moonAt(12.0, kDefaultMoonAge));
  EXPECT_FALSE(noon.moon);
  EXPECT_EQ(noon.direction, skyAt(12.0).sunDirection);
  EXPECT_EQ(noon.colour, skyAt(12.0).sunColour);

  const KeyLight midnight = keyLight(skyAt(0.0), moon);
  EXPECT_TRUE(midnight.moon);
  EXPECT_EQ(midnight.direction, moon.direction);
  EXPECT_GT(luminance(midnight.colour), 0.1f);
  EXPECT_GT(luminance(midnight.ambient), luminance(skyAt(0.0).ambient));  // the moonlit sky
  // No moon up: nothing leads, only the night's faint ambient is left.
  const KeyLight moonless = keyLight(skyAt(0.0), moonAt(0.0, 0.0));
  EXPECT_FALSE(moonless.moon);
  EXPECT_LT(luminance(moonless.colour), 0.01f);

  // Through the dusk, minute by minute, the light on the land never jumps.
  float last = luminance(keyLight(skyAt(17.5), moonAt(17.5, kDefaultMoonAge)).colour);
  for (double hours = 17.5; hours < 19.5; hours += 1.0 / 60.0) {
    const float now = luminance(keyLight(skyAt(hours), moonAt(hours, kDefaultMoonAge)).colour);
    EXPECT_LT(std::fabs(now - last), 0.02f) << hours;
    last = now;
  }
}

TEST(Night, TheStarsShowAtNightAndTurnAboutThePole) {
  EXPECT_EQ(starVisibility(skyAt(12.0).sunDirection), 0.0f);
  EXPECT_EQ(starVisibility(skyAt(18.0).sunDirection), 0.0f);
  EXPECT_EQ(starVisibility(skyAt(0.0).sunDirection), 1.0f);
  const glm::vec3 pole = celestialPole();
  EXPECT_GT(pole.y, 0.3f);  // up in the north
  EXPECT_LT(pole.z, 0.0f);
  for (double hours : {0.0, 5.0, 13.0}) EXPECT_LT(glm::length(worldToStars(hours) * pole - pole), 1e-5f);
  // A star rising in the east at 20:00 stands high in the south-west at 2:00.
  const glm::vec3 star = worldToStars(20.0) * glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 later = glm::transpose(worldToStars(2.0)) * star;
  EXPECT_GT(later.y, 0.5f);
  EXPECT_GT(later.z, 0.0f);
  EXPECT_LT(later.x, 0.1f);
}

TEST(Night, TheEyeAdaptsToTheDuskNotToTheDay) {
  EXPECT_EQ(darkAdaptation(0.05), 1.0);
  EXPECT_EQ(darkAdaptation(1.0e-2), 1.0);
  EXPECT_GT(darkAdaptation(1.0e-4), darkAdaptation(1.0e-3));
  EXPECT_EQ(darkAdaptation(0.0), 400.0);
  // The day's sky and its sunsets are shown as they were (the image tests' scenes).
  for (double altitude : {0.0, 300.0, 2000.0}) {
    for (double hours : {12.0, 15.5, 17.0, 17.7}) {
      EXPECT_EQ(bakeAirTables(air(), skyAt(hours).sunDirection, altitude, 30000.0).exposure, 1.0) << hours << " " << altitude;
    }
  }
}

TEST(Night, TheDuskGlowsInTheWestAndTheNightIsDarkBlueNotBlack) {
  const AirTables dusk = bakeAirTables(air(), skyAt(19.0).sunDirection, 300.0, 30000.0);
  const AirTables night = bakeAirTables(air(), skyAt(23.0).sunDirection, 300.0, 30000.0);
  EXPECT_GT(dusk.exposure, 10.0);
  EXPECT_LE(night.exposure, 400.0);
  // At 19:00 the west still glows over the east.
  const glm::dvec3 west = tableSkyRadiance(dusk, air(), glm::vec3(-1.0f, 0.03f, 0.0f));
  const glm::dvec3 east = tableSkyRadiance(dusk, air(), glm::vec3(1.0f, 0.03f, 0.0f));
  EXPECT_GT(west.r, 2.0 * east.r);
  // Shown, the dusk's horizon is brighter than the night's; the night's sky is a dark blue.
  EXPECT_GT(luminance(dusk.state.horizonColour), luminance(night.state.horizonColour) + 0.02f);
  const glm::vec3 zenith = night.state.zenithColour;
  EXPECT_GT(zenith.b, 8.0f / 255.0f);
  EXPECT_LT(zenith.b, 40.0f / 255.0f);
  EXPECT_GT(zenith.b, zenith.r);
}

}  // namespace
}  // namespace sky
