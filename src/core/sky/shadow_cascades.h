// The sun's shadows (--shadows): cascaded shadow maps. The view from the eye out to a reach of
// some tens of kilometres is cut into slices by depth, each slice's bounding sphere seen by an
// orthographic camera along the sunlight. Everything here is the maths, with no GL in it: the
// render layer draws the casters each cascade's frustum holds into one layer of a depth texture
// array, and the surfaces look their position up in the first cascade whose sphere holds them.
//
// Stable as the plane flies: a sphere's radius depends only on the field of view, the aspect and
// the slice, so it never changes in flight, and its centre is snapped in world coordinates to
// the map's texel grid across the light, so a world point keeps its place within a texel and the
// shadow edges do not crawl. Everything the GPU gets is relative to the camera (computed in
// double first), as the rest of the renderer is.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/config/named.h"
#include "core/math/camera.h"
#include "core/math/frustum.h"

namespace sky {

// auto: what the target affords (high on the desktop, low in the page).
enum class ShadowQuality { Auto, Off, Low, High };
// Every quality and its name in flags, URL parameters and the settings file.
inline constexpr Named<ShadowQuality> kShadowQualities[] = {
    {ShadowQuality::Auto, "auto"}, {ShadowQuality::Off, "off"}, {ShadowQuality::Low, "low"}, {ShadowQuality::High, "high"}};
inline const char* shadowQualityName(ShadowQuality q) { return nameIn(kShadowQualities, q); }

struct ShadowConfig {
  int cascades = 0;           // 0: no shadows
  int resolution = 1024;      // texels along a side of each cascade's map
  double firstSplit = 100.0;  // metres of view depth the first cascade covers
  double reach = 20000.0;     // metres of view depth the last one ends at (at most the far plane)
  int taps = 1;               // filtered lookups a fragment (each one a 2 x 2 comparison)
};
// The figures of a quality (auto must be resolved first: it gives off).
ShadowConfig shadowConfig(ShadowQuality q);

// Where the highest casters can be: the ground's highest peaks (continents: near 4000 m).
inline constexpr double kHighestGround = 5000.0;
// Below this sine of the sun's elevation (about 1 degree) the sun casts no shadows: it is
// dim and red, and the casters' reach toward it would be hundreds of kilometres.
inline constexpr double kLowestShadowSun = 0.017;
// Casters are drawn from at most this far toward the sun from a cascade's centre (metres).
inline constexpr double kMostCasterReach = 100000.0;

struct ShadowCascade {
  double nearMetres = 0.0, farMetres = 0.0;  // the slice of view depth it was made for
  glm::vec3 centre{0.0f};      // its sphere's centre, relative to the camera (snapped)
  float radius = 0.0f;         // metres; the map spans the diameter
  float texelMetres = 0.0f;    // the world size of one texel of its map
  // Camera-relative position to the light's clip space [-1, 1]^3 (depth: 0 at the casters'
  // furthest reach toward the sun).
  glm::mat4 lightViewProjection{1.0f};
  // What can shade the slice (camera-relative): boxes inside the light's box that, swept along
  // the sunlight down to sea level (nothing lower receives light), meet the slice of the view.
  // So a cascade draws only the ground whose shadow can reach its slice: a low hill shades a few
  // kilometres, a high peak tens, and nothing the sphere's box merely holds.
  Frustum casters{glm::mat4(1.0f)};
};

struct ShadowSetup {
  std::vector<ShadowCascade> cascades;  // empty: no shadows this frame
  int resolution = 0;
  int taps = 1;
  // 0..1: how dark the shadows are. They fade in as the sun rises from kLowestShadowSun to three
  // times that (about 3 degrees), so they do not appear or vanish at once at dawn and dusk.
  float strength = 0.0f;
};

// The view depth at which each cascade ends: geometric from firstSplit to the reach (clipped to
// the far plane), so every cascade holds about the same number of texels per pixel.
std::vector<double> shadowSplits(const ShadowConfig& config, double farPlane);

// The cascades for this camera and sun (unit, toward the sun). `casterTop`: the highest a
// caster can be (the ground's highest, or the plane above it), metres.
ShadowSetup shadowCascades(const Camera& camera, const glm::dvec3& sunDirection, const ShadowConfig& config,
                           double casterTop);

// Where a camera-relative point falls in a cascade's map: texel coordinates (x, y) from the
// map's corner and the depth 0..1, as the fragment shader finds them (shaders/lit_surface.glsl).
glm::dvec3 shadowMapCoordinates(const ShadowCascade& cascade, int resolution, const glm::dvec3& relative);

}  // namespace sky
