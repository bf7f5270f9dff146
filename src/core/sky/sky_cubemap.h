// The sky as a cube map, baked on the CPU from a SkyState (no image files): a gradient from
// the horizon colour up to the zenith colour, a haze below the horizon that darkens away from
// it, soft clouds, and the sun's disc and glow. At the horizon the colour is exactly
// SkyState::horizonColour, the fog colour, in every direction (the sun and clouds fade out
// just above it). The terrain's fog samples this map behind each fragment, so fogged terrain
// meets the sky without a seam, at the horizon and below it when seen from high up.
//
// Faces and texel order follow OpenGL's cube map rule, so face f uploads as
// GL_TEXTURE_CUBE_MAP_POSITIVE_X + f and texture(samplerCube, d) reads skyColour(sky, d).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/sky/sky_model.h"

namespace sky {

// +X, -X, +Y, -Y, +Z, -Z: GL's face order.
constexpr int kCubeFaces = 6;

struct SkyCubemap {
  int size = 0;  // texels along a face's edge
  // Per face size * size RGBA8 texels, row t = 0 first, as glTexImage2D reads them; alpha holds
  // how opaque the clouds are (0..1), which hides the stars and the moon (shaders/sky.frag).
  std::array<std::vector<std::uint8_t>, kCubeFaces> faces;
};

// The (unnormalised) direction through face coordinates s, t in [0, 1].
glm::vec3 cubeDirection(int face, float s, float t);

// The inverse, as GL's lookup does it: the face a direction hits and s, t on it.
struct CubeCoords {
  int face = 0;
  float s = 0.5f, t = 0.5f;
};
CubeCoords cubeCoords(const glm::vec3& direction);

// How opaque the clouds are: 0 is a clear sky, 1 thick cloud where there is any.
constexpr float kDefaultCloudOpacity = 0.8f;

// The sky's colour (display RGB, 0..1) along unit `direction`: the gradient, then clouds and sun.
glm::vec3 skyColour(const SkyState& sky, const glm::vec3& direction, float cloudOpacity = kDefaultCloudOpacity);
// The gradient alone (--air fog): horizon to zenith, and the haze below the horizon.
glm::vec3 gradientSky(const SkyState& sky, const glm::vec3& direction);
// How much cloud there is along unit `direction` (0..1, before the opacity): one fixed layer.
float cloudCover(const glm::vec3& direction);
// Clouds (`cover` of them) and the sun's disc over a clear sky's colour `clear` (above the
// horizon only; both fade in over a band just above it, so the horizon stays the clear sky's),
// lit by the sky's sun and ambient. `glowStrength` scales the painted glow round the sun (0
// where the clear sky has its own halo).
glm::vec3 withCloudsAndSun(const SkyState& sky, const glm::vec3& direction, glm::vec3 clear, float cover,
                           float cloudOpacity, float glowStrength);

// Bakes all six faces; deterministic (a fixed cloud seed). 128 texels take under 10 ms.
SkyCubemap bakeSkyCubemap(const SkyState& sky, int size = 128, float cloudOpacity = kDefaultCloudOpacity);
// The cloud cover of every texel of a size x size cube map: the costly part of a bake and the
// same for every sky, so a sky baked again and again (air_tables.h) computes it once.
struct CloudCover {
  int size = 0;
  std::array<std::vector<float>, kCubeFaces> faces;  // as SkyCubemap's, one value a texel
};
CloudCover bakeCloudCover(int size);

// The same from any sky: `colourAlong(unit direction, cloud cover)` in display RGB; the cover
// from `clouds` when given (and of this size), else computed; alpha the cover times `cloudOpacity`.
SkyCubemap bakeSkyCubemap(const std::function<glm::vec3(const glm::vec3&, float)>& colourAlong, int size,
                          const CloudCover* clouds = nullptr, float cloudOpacity = kDefaultCloudOpacity);

}  // namespace sky
