// The baked sky cube map: GL's face layout, the horizon equal to the fog colour all round,
// the zenith colour overhead, the sun where the SkyState puts it, and one bake per sky state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <glm/geometric.hpp>

#include "core/sky/sky_cubemap.h"
#include "core/sky/sky_model.h"

namespace sky {
namespace {

glm::vec3 texel(const SkyCubemap& map, int face, int i, int j) {
  const std::uint8_t* p = &map.faces[face][(static_cast<std::size_t>(j) * map.size + i) * 4];
  return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

// Nearest-texel lookup, as a GPU would sample along `direction`.
glm::vec3 sample(const SkyCubemap& map, const glm::vec3& direction) {
  const CubeCoords c = cubeCoords(direction);
  const int i = std::min(static_cast<int>(c.s * map.size), map.size - 1);
  const int j = std::min(static_cast<int>(c.t * map.size), map.size - 1);
  return texel(map, c.face, i, j);
}

float maxDifference(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 d = glm::abs(a - b);
  return std::max({d.r, d.g, d.b});
}

TEST(SkyCubemap, FacesFollowGlCubeMapRule) {
  const glm::vec3 axes[kCubeFaces] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int face = 0; face < kCubeFaces; ++face) {
    EXPECT_EQ(cubeDirection(face, 0.5f, 0.5f), axes[face]);
    // GL's table: on the side faces t grows downwards (-y).
    if (face != 2 && face != 3) {
      EXPECT_LT(cubeDirection(face, 0.5f, 0.9f).y, 0.0f);
    }
    for (const float s : {0.1f, 0.5f, 0.8f}) {
      for (const float t : {0.2f, 0.5f, 0.7f}) {
        const CubeCoords c = cubeCoords(cubeDirection(face, s, t));
        EXPECT_EQ(c.face, face);
        EXPECT_NEAR(c.s, s, 1e-6f);
        EXPECT_NEAR(c.t, t, 1e-6f);
      }
    }
  }
}

// The two texel rows either side of the horizon on every side face, at several times of day
// (sunset included: the sun sits on the horizon then), are the fog colour.
TEST(SkyCubemap, HorizonIsTheFogColourAllRound) {
  for (const double hours : {7.0, 12.0, 15.5, 18.0, 18.2, 23.0}) {
    const SkyState sky = skyAt(hours);
    const SkyCubemap map = bakeSkyCubemap(sky);
    for (const int face : {0, 1, 4, 5}) {
      for (const int j : {map.size / 2 - 1, map.size / 2}) {
        for (int i = 0; i < map.size; ++i) {
          ASSERT_LE(maxDifference(texel(map, face, i, j), sky.horizonColour), 2.0f / 255.0f)
              << "time " << hours << " face " << face << " texel " << i << ", " << j;
        }
      }
    }
  }
}

// Clear sky, sun well away from the zenith (its wide glow reaches far at noon).
TEST(SkyCubemap, ZenithColourOverhead) {
  for (const double hours : {7.0, 9.0, 17.0, 2.0}) {
    const SkyState sky = skyAt(hours);
    const SkyCubemap map = bakeSkyCubemap(sky, 128, 0.0f);
    const int c = map.size / 2;
    EXPECT_LE(maxDifference(texel(map, 2, c, c), sky.zenithColour), 0.05f) << "time " << hours;
  }
}

// Towards the sun versus straight away from it, and versus the mirrored azimuth at the same
// elevation (so not just sky against ground haze): with the default clouds the sun is still
// the brightest; in a clear sky by a wide margin.
TEST(SkyCubemap, SunSideIsBrighter) {
  const auto brightness = [](const glm::vec3& c) { return c.r + c.g + c.b; };
  for (const double hours : {8.0, 10.0, 12.0, 15.5, 17.0}) {
    const SkyState sky = skyAt(hours);
    const glm::vec3 away = -sky.sunDirection;
    const glm::vec3 across(-sky.sunDirection.x, sky.sunDirection.y, -sky.sunDirection.z);
    for (const float clouds : {kDefaultCloudOpacity, 0.0f}) {
      const SkyCubemap map = bakeSkyCubemap(sky, 128, clouds);
      const float margin = clouds > 0.0f ? 0.0f : 0.5f;
      const float toSun = brightness(sample(map, sky.sunDirection));
      EXPECT_GT(toSun, brightness(sample(map, away)) + margin) << "time " << hours << " clouds " << clouds;
      EXPECT_GT(toSun, brightness(sample(map, across)) + margin) << "time " << hours << " clouds " << clouds;
    }
  }
}

TEST(SkyCubemap, DependsOnlyOnTheSkyNotOnEarlierBakes) {
  // The renderer bakes again whenever the time of day changes and re-uploads the last bake
  // after a lost context: a bake must be a function of its SkyState alone.
  const SkyCubemap first = bakeSkyCubemap(skyAt(16.0), 64);
  const SkyCubemap dusk = bakeSkyCubemap(skyAt(19.5), 64);
  const SkyCubemap again = bakeSkyCubemap(skyAt(16.0), 64);
  ASSERT_EQ(first.size, 64);
  int differing = 0;
  for (int face = 0; face < kCubeFaces; ++face) {
    ASSERT_EQ(first.faces[face].size(), 64u * 64u * 4u);
    EXPECT_EQ(first.faces[face], again.faces[face]) << "face " << face;
    differing += first.faces[face] != dusk.faces[face];
  }
  EXPECT_EQ(differing, kCubeFaces) << "the time of day did not change every face";
}

}  // namespace
}  // namespace sky
