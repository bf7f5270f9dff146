// The sun's shadow cascades (core/sky/shadow_cascades.h): every slice of the view lies in its
// cascade's map, casters toward the sun are inside the map's depth range and nearer the light,
// a world point keeps its place within a texel while the camera moves (no crawling edges), at
// the origin and 1e8 m from it, and the qualities and a sun below the horizon give what they say.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "core/sky/shadow_cascades.h"
#include "core/sky/sky_model.h"

namespace sky {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

glm::dvec3 towards(double elevation, double azimuth) {
  const double e = elevation * kDegree, a = azimuth * kDegree;
  return {std::cos(e) * std::cos(a), std::sin(e), std::cos(e) * std::sin(a)};
}

Camera cameraAt(const glm::dvec3& position, double headingDegrees, double pitchDegrees) {
  Camera c;
  c.position = position;
  c.aspect = 16.0f / 9.0f;
  c.farPlane = 60000.0f;
  c.lookAlong(towards(pitchDegrees, headingDegrees), {0.0, 1.0, 0.0});
  return c;
}

// The 8 corners of the view between depths a and b, relative to the camera.
std::vector<glm::dvec3> sliceCorners(const Camera& c, double a, double b) {
  const double tanY = std::tan(c.fovY * 0.5), tanX = tanY * c.aspect;
  std::vector<glm::dvec3> out;
  for (const double d : {a, b}) {
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) out.push_back(c.front * d + c.right * (sx * d * tanX) + c.up * (sy * d * tanY));
    }
  }
  return out;
}

const ShadowConfig kHigh = shadowConfig(ShadowQuality::High);

TEST(ShadowCascades, QualitiesAndTheSunBelowTheHorizon) {
  EXPECT_EQ(shadowConfig(ShadowQuality::Off).cascades, 0);
  EXPECT_EQ(shadowConfig(ShadowQuality::Auto).cascades, 0) << "auto is resolved by the target before";
  EXPECT_EQ(shadowConfig(ShadowQuality::Low).cascades, 3);
  EXPECT_EQ(kHigh.cascades, 4);
  EXPECT_GT(kHigh.resolution, shadowConfig(ShadowQuality::Low).resolution);
  EXPECT_STREQ(shadowQualityName(ShadowQuality::High), "high");

  const Camera cam = cameraAt({0.0, 500.0, 0.0}, 0.0, -5.0);
  EXPECT_EQ(shadowCascades(cam, towards(30.0, 20.0), kHigh, kHighestGround).cascades.size(), 4u);
  EXPECT_TRUE(shadowCascades(cam, towards(30.0, 20.0), shadowConfig(ShadowQuality::Off), kHighestGround).cascades.empty());
  EXPECT_TRUE(shadowCascades(cam, glm::dvec3(skyAt(0.0).sunDirection), kHigh, kHighestGround).cascades.empty())
      << "midnight";
  EXPECT_TRUE(shadowCascades(cam, towards(0.5, 180.0), kHigh, kHighestGround).cascades.empty()) << "sun on the horizon";
}

TEST(ShadowCascades, ShadowsFadeInAsTheSunRisesFromTheHorizon) {
  const Camera cam = cameraAt({0.0, 500.0, 0.0}, 0.0, -5.0);
  float last = 0.0f;
  for (double elevation = 1.0; elevation <= 6.0; elevation += 0.25) {
    const ShadowSetup s = shadowCascades(cam, towards(elevation, 180.0), kHigh, kHighestGround);
    if (s.cascades.empty()) continue;
    EXPECT_GE(s.strength, last) << elevation << " degrees";
    last = s.strength;
  }
  EXPECT_LT(shadowCascades(cam, towards(1.1, 180.0), kHigh, kHighestGround).strength, 0.1f) << "faint at first";
  EXPECT_EQ(shadowCascades(cam, towards(4.0, 180.0), kHigh, kHighestGround).strength, 1.0f) << "full by 3 degrees";
  EXPECT_EQ(shadowCascades(cam, towards(60.0, 180.0), kHigh, kHighestGround).strength, 1.0f);
}

TEST(ShadowCascades, SplitsGrowGeometricallyToTheReachOrTheFarPlane) {
  const std::vector<double> ends = shadowSplits(kHigh, 60000.0);
  ASSERT_EQ(ends.size(), 4u);
  EXPECT_DOUBLE_EQ(ends.front(), kHigh.firstSplit);
  EXPECT_DOUBLE_EQ(ends.back(), kHigh.reach);
  for (std::size_t i = 1; i + 1 < ends.size(); ++i) {
    EXPECT_NEAR(ends[i] / ends[i - 1], ends[i + 1] / ends[i], 1e-9) << "geometric";
  }
  const std::vector<double> near = shadowSplits(kHigh, 5000.0);
  EXPECT_DOUBLE_EQ(near.back(), 5000.0) << "never beyond the far plane";
  for (std::size_t i = 1; i < near.size(); ++i) EXPECT_GT(near[i], near[i - 1]);
}

// Each slice's corners fall inside its own map, with depths inside [0, 1], for suns high and low
// and cameras level, diving and climbing.
TEST(ShadowCascades, EachSliceOfTheViewLiesInItsMap) {
  for (const double sunElevation : {3.0, 25.0, 70.0, 89.5}) {
    for (const double pitch : {-60.0, 0.0, 30.0}) {
      const Camera cam = cameraAt({120.0, 800.0, -40.0}, 37.0, pitch);
      const ShadowSetup s = shadowCascades(cam, towards(sunElevation, 200.0), kHigh, kHighestGround);
      ASSERT_EQ(s.cascades.size(), 4u);
      for (const ShadowCascade& c : s.cascades) {
        for (const glm::dvec3& p : sliceCorners(cam, c.nearMetres, c.farMetres)) {
          const glm::dvec3 m = shadowMapCoordinates(c, s.resolution, p);
          EXPECT_GE(m.x, 0.0);
          EXPECT_LE(m.x, s.resolution);
          EXPECT_GE(m.y, 0.0);
          EXPECT_LE(m.y, s.resolution);
          EXPECT_GT(m.z, 0.0) << "sun " << sunElevation << ", pitch " << pitch;
          EXPECT_LT(m.z, 1.0);
          EXPECT_LE(glm::length(p - glm::dvec3(c.centre)), c.radius * (1.0 + 1e-6)) << "inside the sphere";
        }
      }
    }
  }
}

// A peak toward a low sun (4 degrees) that shades a valley: the same texel, nearer the light, and
// inside the depth range, though the peak stands 68 km toward the sun.
TEST(ShadowCascades, CastersTowardTheSunAreInTheMapAndNearer) {
  const glm::dvec3 sun = towards(4.0, 170.0);
  const Camera cam = cameraAt({0.0, 300.0, 0.0}, 10.0, -10.0);
  const ShadowSetup s = shadowCascades(cam, sun, kHigh, kHighestGround);
  ASSERT_FALSE(s.cascades.empty());
  for (const ShadowCascade& c : s.cascades) {
    // A receiver on the sea below the sphere's centre, or in the sphere's lowest part.
    const double groundY = std::max(0.0, cam.position.y + c.centre.y - 0.5 * c.radius);
    const glm::dvec3 receiver(c.centre.x, groundY - cam.position.y, c.centre.z);
    const glm::dvec3 peak = receiver + sun * ((kHighestGround - groundY) / sun.y);  // at the caster top
    const glm::dvec3 r = shadowMapCoordinates(c, s.resolution, receiver), p = shadowMapCoordinates(c, s.resolution, peak);
    EXPECT_NEAR(p.x, r.x, 1e-2);
    EXPECT_NEAR(p.y, r.y, 1e-2);
    EXPECT_GE(p.z, 0.0) << "the caster is within the map's depth range";
    EXPECT_LT(p.z, r.z) << "and nearer the light than what it shades";
  }
}

// The casters a cascade draws: a peak toward the sun that shades the ground in its slice is in, a
// hill in its place is not;
// a box 400 m ahead of a camera facing a low sun, nearer than the far cascade's slice, is not (it
// shades what lies further from the sun); with the sun behind the camera it shades the ground
// about 1.6 km on, in the third cascade's slice, and not the fourth's.
TEST(ShadowCascades, CastersAreWhatCanShadeTheSlice) {
  const Camera cam = cameraAt({0.0, 300.0, 0.0}, 0.0, -10.0);  // facing east, 300 m over the sea
  const glm::vec3 seen = glm::vec3(cam.front * 400.0);      // in the second slice, 230 m up
  const glm::vec3 boxLo = seen - 20.0f, boxHi = seen + 20.0f;
  const glm::dvec3 eastSun = towards(8.0, 0.0), westSun = towards(8.0, 180.0);
  const ShadowSetup ahead = shadowCascades(cam, eastSun, kHigh, kHighestGround);
  ASSERT_EQ(ahead.cascades.size(), 4u);
  const ShadowCascade& far = ahead.cascades.back();
  EXPECT_FALSE(far.casters.intersects(boxLo, boxHi)) << "the sun ahead: the box cannot shade the far slice";
  EXPECT_TRUE(ahead.cascades[1].casters.intersects(boxLo, boxHi)) << "but it is in the second slice, lit";

  const glm::dvec3 ground(25000.0, -300.0, 0.0);  // sea level 25 km ahead: in the far slice
  const glm::vec3 peak = glm::vec3(ground + eastSun * (2000.0 / eastSun.y));  // 2000 m up, 14 km toward the sun
  EXPECT_TRUE(far.casters.intersects(peak - glm::vec3(50.0f, 2000.0f, 50.0f), peak + 50.0f)) << "the peak";
  EXPECT_FALSE(far.casters.intersects(peak - glm::vec3(50.0f, 2000.0f, 50.0f), peak - glm::vec3(-50.0f, 1800.0f, -50.0f)))
      << "a hill 200 m high there shades only 1.4 km on, beyond the view";

  const ShadowSetup behind = shadowCascades(cam, westSun, kHigh, kHighestGround);
  EXPECT_TRUE(behind.cascades[2].casters.intersects(boxLo, boxHi)) << "the sun behind: it shades ground ahead";
  EXPECT_FALSE(behind.cascades[3].casters.intersects(boxLo, boxHi)) << "but not as far as the last slice";
}

// The camera moves by fractions of a texel; a fixed world point stays at the same place within
// its texel in every cascade (the maps move by whole texels), and the spheres keep their size.
void expectStableUnderMotion(const glm::dvec3& origin) {
  const glm::dvec3 sun = towards(35.0, 120.0);
  const glm::dvec3 point = origin + glm::dvec3(60.0, -700.0, 25.0);  // on the ground ahead
  const Camera first = cameraAt(origin, 20.0, -15.0);
  const ShadowSetup a = shadowCascades(first, sun, kHigh, kHighestGround);
  for (const glm::dvec3 step : {glm::dvec3(0.37, 0.11, -0.52), glm::dvec3(3.9, -1.3, 7.7), glm::dvec3(-41.3, 2.0, 15.1)}) {
    const Camera moved = cameraAt(origin + step, 20.0, -15.0);
    const ShadowSetup b = shadowCascades(moved, sun, kHigh, kHighestGround);
    ASSERT_EQ(a.cascades.size(), b.cascades.size());
    for (std::size_t i = 0; i < a.cascades.size(); ++i) {
      EXPECT_EQ(a.cascades[i].radius, b.cascades[i].radius);
      const glm::dvec3 ma = shadowMapCoordinates(a.cascades[i], a.resolution, point - first.position);
      const glm::dvec3 mb = shadowMapCoordinates(b.cascades[i], b.resolution, point - moved.position);
      const auto within = [](double v) { return v - std::floor(v); };
      // Whole texels apart (the fractions agree, modulo a wrap near 0 or 1).
      const double fx = std::fabs(within(ma.x) - within(mb.x)), fy = std::fabs(within(ma.y) - within(mb.y));
      EXPECT_LT(std::min(fx, 1.0 - fx), 2e-3) << "cascade " << i << " at " << origin.x;
      EXPECT_LT(std::min(fy, 1.0 - fy), 2e-3) << "cascade " << i << " at " << origin.x;
    }
  }
}

TEST(ShadowCascades, AWorldPointKeepsItsPlaceInItsTexelAsTheCameraMoves) {
  expectStableUnderMotion({0.0, 900.0, 0.0});
  expectStableUnderMotion({1e8, 900.0, -1e8});
}

}  // namespace
}  // namespace sky
