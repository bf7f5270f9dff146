#include "core/sky/sky_cubemap.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/math/noise.h"

namespace sky {

namespace {

// Soft clouds: FBM on a flat layer overhead, seen through the direction.
const Fbm& cloudNoise() {
  static const Fbm noise(0xc10d5u, FbmParams{4, 0.5, 2.0, 1.0, 1.0, 0.0});
  return noise;
}

// The sun's disc: 0.7 degrees in radius (the real one is 0.27), with a soft rim from 0.5.
const float kCosSunRadius = std::cos(0.0125f), kCosSunCore = std::cos(0.0088f);
// Sun and clouds fade in over this band of elevation (sine) above the horizon, so the
// horizon itself stays the fog colour; the low sun dims as it sets, as if behind haze.
constexpr float kHorizonBandLow = 0.02f, kHorizonBandHigh = 0.12f;

}  // namespace

glm::vec3 cubeDirection(int face, float s, float t) {
  const float a = 2.0f * s - 1.0f, b = 2.0f * t - 1.0f;
  switch (face) {
    case 0: return {1.0f, -b, -a};
    case 1: return {-1.0f, -b, a};
    case 2: return {a, 1.0f, b};
    case 3: return {a, -1.0f, -b};
    case 4: return {a, -b, 1.0f};
    default: return {-a, -b, -1.0f};
  }
}

CubeCoords cubeCoords(const glm::vec3& d) {
  const glm::vec3 m = glm::abs(d);
  CubeCoords c;
  float sc, tc, ma;  // GL's table: major axis, then the two minor coordinates
  if (m.x >= m.y && m.x >= m.z) {
    c.face = d.x >= 0.0f ? 0 : 1;
    sc = d.x >= 0.0f ? -d.z : d.z;
    tc = -d.y;
    ma = m.x;
  } else if (m.y >= m.z) {
    c.face = d.y >= 0.0f ? 2 : 3;
    sc = d.x;
    tc = d.y >= 0.0f ? d.z : -d.z;
    ma = m.y;
  } else {
    c.face = d.z >= 0.0f ? 4 : 5;
    sc = d.z >= 0.0f ? d.x : -d.x;
    tc = -d.y;
    ma = m.z;
  }
  c.s = 0.5f * (sc / ma + 1.0f);
  c.t = 0.5f * (tc / ma + 1.0f);
  return c;
}

glm::vec3 gradientSky(const SkyState& sky, const glm::vec3& d) {
  const float e = d.y;  // sine of the elevation
  if (e <= 0.0f) {
    // Below the horizon: the haze darkens (and greys) slowly towards the ground far below.
    const glm::vec3 haze = sky.horizonColour * glm::vec3(0.72f, 0.74f, 0.78f);
    return glm::mix(sky.horizonColour, haze, glm::smoothstep(0.0f, 1.0f, -e));
  }
  // Flat at the horizon (smoothstep has zero slope there), the zenith colour from ~30 deg up.
  return glm::mix(sky.horizonColour, sky.zenithColour, glm::smoothstep(0.0f, 0.55f, e));
}

float cloudCover(const glm::vec3& d) {
  if (d.y < kHorizonBandLow) return 0.0f;
  // Clouds on a layer overhead: x, z where the ray meets it. Soft edges, so the texels of a
  // 128 px face do not show as steps.
  const float k = 1.6f / (d.y + 0.15f);
  const float n = static_cast<float>(cloudNoise().height(d.x * k, d.z * k));
  return glm::smoothstep(-0.05f, 0.75f, n);
}

glm::vec3 withCloudsAndSun(const SkyState& sky, const glm::vec3& d, glm::vec3 c, float cover, float cloudOpacity,
                           float glowStrength) {
  const float e = d.y;
  const float band = glm::smoothstep(kHorizonBandLow, kHorizonBandHigh, e);
  if (band <= 0.0f) return c;
  cover *= glm::clamp(cloudOpacity, 0.0f, 1.0f) * band;
  const float cosAngle = glm::dot(d, sky.sunDirection);
  const float towardSun = glm::max(cosAngle, 0.0f);
  const glm::vec3 cloud = sky.ambient * 1.4f + sky.sunColour * (0.55f + 0.35f * towardSun * towardSun);
  c = glm::mix(c, glm::min(cloud, glm::vec3(1.0f)), cover);

  // The sun: a soft-edged disc and two glows (wide and tight), dimmed where clouds cover it.
  const float disc = glm::smoothstep(kCosSunRadius, kCosSunCore, cosAngle);
  const float glow = glowStrength * (0.30f * std::pow(towardSun, 6.0f) + 0.45f * std::pow(towardSun, 90.0f));
  c += sky.sunColour * (glow * (1.0f - 0.6f * cover) + 1.6f * disc * (1.0f - cover)) * band;
  return glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
}

glm::vec3 skyColour(const SkyState& sky, const glm::vec3& d, float cloudOpacity) {
  if (d.y <= 0.0f) return gradientSky(sky, d);
  return withCloudsAndSun(sky, d, gradientSky(sky, d), cloudCover(d), cloudOpacity, 1.0f);
}

SkyCubemap bakeSkyCubemap(const std::function<glm::vec3(const glm::vec3&, float)>& colourAlong, int size,
                          const CloudCover* clouds, float cloudOpacity) {
  SkyCubemap map;
  map.size = size;
  for (int face = 0; face < kCubeFaces; ++face) {
    std::vector<std::uint8_t>& texels = map.faces[face];
    texels.resize(static_cast<std::size_t>(size) * size * 4);
    std::uint8_t* out = texels.data();
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        const float s = (static_cast<float>(i) + 0.5f) / static_cast<float>(size);
        const float t = (static_cast<float>(j) + 0.5f) / static_cast<float>(size);
        const glm::vec3 d = glm::normalize(cubeDirection(face, s, t));
        const float cover = clouds && clouds->size == size ? clouds->faces[face][static_cast<std::size_t>(j) * size + i] : cloudCover(d);
        const glm::vec3 c = glm::clamp(colourAlong(d, cover), glm::vec3(0.0f), glm::vec3(1.0f));
        out[0] = static_cast<std::uint8_t>(std::lround(c.r * 255.0f));
        out[1] = static_cast<std::uint8_t>(std::lround(c.g * 255.0f));
        out[2] = static_cast<std::uint8_t>(std::lround(c.b * 255.0f));
        out[3] = static_cast<std::uint8_t>(std::lround(glm::clamp(cover * cloudOpacity, 0.0f, 1.0f) * 255.0f));  // for the stars
        out += 4;
      }
    }
  }
  return map;
}

SkyCubemap bakeSkyCubemap(const SkyState& sky, int size, float cloudOpacity) {
  return bakeSkyCubemap(
      [&](const glm::vec3& d, float cover) {
        return d.y <= 0.0f ? gradientSky(sky, d) : withCloudsAndSun(sky, d, gradientSky(sky, d), cover, cloudOpacity, 1.0f);
      },
      size, nullptr, cloudOpacity);
}

CloudCover bakeCloudCover(int size) {
  CloudCover clouds;
  clouds.size = size;
  for (int face = 0; face < kCubeFaces; ++face) {
    clouds.faces[face].resize(static_cast<std::size_t>(size) * size);
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        const float s = (static_cast<float>(i) + 0.5f) / static_cast<float>(size);
        const float t = (static_cast<float>(j) + 0.5f) / static_cast<float>(size);
        clouds.faces[face][static_cast<std::size_t>(j) * size + i] = cloudCover(glm::normalize(cubeDirection(face, s, t)));
      }
    }
  }
  return clouds;
}

}  // namespace sky
