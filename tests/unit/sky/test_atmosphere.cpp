// The atmosphere's scattering (core/sky/atmosphere.h) and its baked tables (air_tables.h):
// the colours a sky must have, energy that is never negative or NaN, and the aerial
// perspective tending to the sky's colour with distance.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "core/sky/air_tables.h"
#include "core/sky/atmosphere.h"
#include "core/sky/sky_model.h"

namespace sky {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

const Atmosphere& earth() {
  static const Atmosphere air;
  return air;
}

// A unit direction at `elevation` degrees, `azimuth` degrees from +x towards +z.
glm::dvec3 towards(double elevation, double azimuth) {
  const double e = elevation * kDegree, a = azimuth * kDegree;
  return {std::cos(e) * std::cos(a), std::sin(e), std::cos(e) * std::sin(a)};
}

// Blue over red: how blue a colour is.
double blueness(const glm::dvec3& c) { return c.b / c.r; }

bool finiteAndNonNegative(const glm::dvec3& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0;
}

TEST(Atmosphere, ZenithIsBluerThanTheHorizonAtNoon) {
  const glm::dvec3 sun(skyAt(12.0).sunDirection);
  for (const double altitude : {0.0, 500.0, 3000.0}) {
    const glm::dvec3 zenith = earth().skyRadiance(altitude, {0.0, 1.0, 0.0}, sun);
    // The horizon across from the sun and away from it, a degree above level.
    for (const double azimuth : {0.0, 90.0, 180.0}) {
      const glm::dvec3 horizon = earth().skyRadiance(altitude, towards(1.0, azimuth), sun);
      EXPECT_GT(blueness(zenith), 1.3 * blueness(horizon)) << "altitude " << altitude << " azimuth " << azimuth;
    }
    EXPECT_GT(blueness(zenith), 3.0) << "the noon zenith is not blue";
  }
}

TEST(Atmosphere, TheSunThroughTheAirIsRedderAtTheHorizonThanAtNoon) {
  const double noonMu = skyAt(12.0).sunDirection.y;
  const glm::dvec3 noon = earth().transmittanceToSpace(0.0, noonMu);
  const glm::dvec3 low = earth().transmittanceToSpace(0.0, std::sin(1.0 * kDegree));
  EXPECT_GT(noon.b, 0.6);  // a clear noon: most of the light gets through
  EXPECT_GT(low.r / low.b, 20.0 * noon.r / noon.b);
  EXPECT_GT(low.r, low.g);
  EXPECT_GT(low.g, low.b);
  // Below the horizon the ground is in the way.
  EXPECT_EQ(earth().transmittanceToSpace(0.0, -0.2), glm::dvec3(0.0));
}

TEST(Atmosphere, EnergyIsNeverNegativeOrNaNForAnySunFromMinus20To90Degrees) {
  for (double sunElevation = -20.0; sunElevation <= 90.0; sunElevation += 5.0) {
    const glm::dvec3 sun = towards(sunElevation, 30.0);
    for (const double altitude : {0.0, 2000.0, 12000.0}) {
      for (double elevation = -90.0; elevation <= 90.0; elevation += 15.0) {
        for (const double azimuth : {0.0, 30.0, 120.0, 210.0}) {
          const glm::dvec3 d = towards(elevation, azimuth);
          const glm::dvec3 sky = earth().skyRadiance(altitude, d, sun);
          ASSERT_TRUE(finiteAndNonNegative(sky)) << "sun " << sunElevation << " altitude " << altitude << " view " << elevation;
          for (const double distance : {10.0, 5000.0, 100000.0}) {
            const PathLight p = earth().aerial(altitude, d, sun, distance);
            ASSERT_TRUE(finiteAndNonNegative(p.inscatter) && finiteAndNonNegative(p.transmittance));
            ASSERT_LE(glm::max(p.transmittance.r, glm::max(p.transmittance.g, p.transmittance.b)), 1.0);
          }
        }
      }
      const glm::dvec3 t = earth().transmittanceToSpace(altitude, sun.y);
      ASSERT_TRUE(finiteAndNonNegative(t));
      ASSERT_LE(t.r, 1.0);
    }
    // The baked tables too, with the lighting they give.
    const AirTables tables = bakeAirTables(earth(), glm::vec3(sun), 300.0, 50000.0);
    for (const float v : tables.aerialInscatter) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << "sun " << sunElevation;
    for (const float v : tables.aerialTransmittance) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f);
    for (const glm::vec3& c : {tables.state.sunColour, tables.state.ambient, tables.state.horizonColour}) {
      ASSERT_TRUE(finiteAndNonNegative(glm::dvec3(c))) << "sun " << sunElevation;
    }
  }
}

TEST(Atmosphere, AerialPerspectiveTendsToTheSkyColourWithDistance) {
  for (const double hours : {12.0, 17.8}) {
    const glm::dvec3 sun(skyAt(hours).sunDirection);
    for (const double azimuth : {0.0, 100.0, 180.0}) {
      const glm::dvec3 d = towards(0.0, azimuth);  // level, from 300 m: the horizon
      const glm::dvec3 sky = earth().skyRadiance(300.0, d, sun);
      double previous = 1e9;
      for (const double distance : {1000.0, 10000.0, 50000.0, 200000.0}) {
        const PathLight p = earth().aerial(300.0, d, sun, distance);
        const double gap = glm::length(p.inscatter - sky) / glm::length(sky);
        EXPECT_LT(gap, previous) << "time " << hours << " azimuth " << azimuth << " at " << distance << " m";
        previous = gap;
      }
      EXPECT_LT(previous, 0.25) << "time " << hours << " azimuth " << azimuth << ": 200 km of air is not the sky";
      EXPECT_LT(earth().aerial(300.0, d, sun, 200000.0).transmittance.g, 0.1);
    }
  }
}

TEST(Atmosphere, SunsetIsRedOrangeTowardsTheSunAndDuskIsDarkBlue) {
  const glm::dvec3 sunset = towards(1.0, 180.0);  // west, a degree up
  const glm::dvec3 below = earth().skyRadiance(300.0, towards(3.0, 180.0), sunset);
  EXPECT_GT(below.r, below.b) << "the sky by the setting sun is not warm";
  const glm::dvec3 dusk = towards(-4.0, 180.0);
  const glm::dvec3 zenith = earth().skyRadiance(300.0, {0.0, 1.0, 0.0}, dusk);
  const glm::dvec3 noon = earth().skyRadiance(300.0, {0.0, 1.0, 0.0}, towards(60.0, 90.0));
  EXPECT_GT(zenith.b, zenith.r) << "the dusk zenith is not blue";
  EXPECT_GT(zenith.b, zenith.g) << "the dusk zenith is not blue";
  EXPECT_LT(zenith.b, 0.2 * noon.b) << "the dusk zenith is not dark";
  EXPECT_GT(zenith.b, 0.0);
}

TEST(Atmosphere, TablesReadBackWhatTheyBaked) {
  const glm::vec3 sun = skyAt(16.5).sunDirection;
  const AirTables t = bakeAirTables(earth(), sun, 800.0, 50000.0);
  for (const double elevation : {-30.0, -3.0, 0.5, 10.0, 60.0}) {
    for (const double azimuth : {10.0, 140.0, 250.0}) {
      const glm::dvec3 d = towards(elevation, azimuth);
      const glm::dvec3 table = tableSkyRadiance(t, earth(), glm::vec3(d));
      if (elevation > 0.0) {
        const glm::dvec3 sky = earth().skyRadiance(800.0, d, glm::dvec3(sun));
        EXPECT_LT(glm::length(table - sky), 0.1 * glm::length(sky) + 2e-3) << elevation << " " << azimuth;
      } else {  // below the level, beyond the terrain's end: the horizon's light, a little dimmer
        const glm::dvec3 horizon = tableSkyRadiance(t, earth(), glm::vec3(towards(0.01, azimuth)));
        EXPECT_LE(table.g, horizon.g * 1.001) << elevation << " " << azimuth;
        EXPECT_GE(table.g, horizon.g * 0.69) << elevation << " " << azimuth;
      }
      for (const double distance : {3000.0, 20000.0, 45000.0}) {
        const PathLight exact = earth().aerial(800.0, d, glm::dvec3(sun), distance), read = tableAerial(t, glm::vec3(d), distance);
        EXPECT_LT(glm::length(read.inscatter - exact.inscatter), 0.12 * glm::length(exact.inscatter) + 2e-3)
            << elevation << " " << azimuth << " " << distance;
        EXPECT_LT(glm::length(read.transmittance - exact.transmittance), 0.05) << elevation << " " << distance;
      }
    }
  }
}

TEST(Atmosphere, LightingComesFromTheSameSun) {
  const AirTables noon = bakeAirTables(earth(), skyAt(12.0).sunDirection, 500.0, 30000.0);
  const AirTables evening = bakeAirTables(earth(), skyAt(17.6).sunDirection, 500.0, 30000.0);
  const AirTables night = bakeAirTables(earth(), skyAt(1.0).sunDirection, 500.0, 30000.0);
  EXPECT_LT(noon.state.sunColour.r / noon.state.sunColour.b, 1.25f);
  EXPECT_GT(evening.state.sunColour.r / evening.state.sunColour.b, 1.8f);
  EXPECT_GT(noon.state.ambient.b, noon.state.ambient.r);  // the blue sky's light
  EXPECT_GT(noon.state.zenithColour.b, noon.state.zenithColour.r);
  EXPECT_LT(night.state.sunColour.r + night.state.sunColour.g + night.state.sunColour.b, 0.01f);
  EXPECT_GT(noon.state.ambient.g, evening.state.ambient.g);
}

}  // namespace
}  // namespace sky
