#include "core/sky/shadow_cascades.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>  // ortho

namespace sky {

ShadowConfig shadowConfig(ShadowQuality q) {
  // Cascades, texels a side, first split and reach (metres), lookups a fragment.
  if (q == ShadowQuality::Low) return {3, 1024, 120.0, 16000.0, 1};   // the page's: 12 MB, one lookup
  if (q == ShadowQuality::High) return {4, 2048, 100.0, 30000.0, 4};  // 64 MB, a softer edge
  return {0, 1024, 100.0, 20000.0, 1};                                // off (and auto, unresolved)
}

std::vector<double> shadowSplits(const ShadowConfig& config, double farPlane) {
  std::vector<double> ends;
  if (config.cascades <= 0) return ends;
  const double reach = std::min(config.reach, farPlane);
  const double first = std::min(config.firstSplit, reach);
  for (int i = 0; i < config.cascades; ++i) {
    const double t = config.cascades == 1 ? 1.0 : static_cast<double>(i) / (config.cascades - 1);
    ends.push_back(i + 1 == config.cascades ? reach : first * std::pow(reach / first, t));
  }
  return ends;
}

ShadowSetup shadowCascades(const Camera& camera, const glm::dvec3& sunDirection, const ShadowConfig& config,
                           double casterTop) {
  ShadowSetup setup;
  const glm::dvec3 sun = glm::normalize(sunDirection);
  setup.resolution = config.resolution;
  setup.taps = config.taps;
  if (config.cascades <= 0 || !(sun.y >= kLowestShadowSun)) return setup;
  const double rise = std::clamp((sun.y - kLowestShadowSun) / (2.0 * kLowestShadowSun), 0.0, 1.0);
  setup.strength = static_cast<float>(rise * rise * (3.0 - 2.0 * rise));  // smoothstep

  // The light's axes: across (right, up) and along the light (toward the ground, -sun).
  const glm::dvec3 along = -sun;
  const glm::dvec3 reference = std::fabs(sun.y) < 0.99 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
  const glm::dvec3 right = glm::normalize(glm::cross(along, reference));
  const glm::dvec3 up = glm::cross(right, along);

  // A slice [a, b] of view depth: corners at a * k and b * k from the axis, k the tangent of
  // the half diagonal of the field of view. Its smallest sphere is centred on the axis where
  // the near and far corners are equally far, or at the far face when that lies beyond it.
  const double tanY = std::tan(static_cast<double>(camera.fovY) * 0.5);
  const double k2 = tanY * tanY * (1.0 + static_cast<double>(camera.aspect) * camera.aspect);
  const std::vector<double> ends = shadowSplits(config, camera.farPlane);
  double a = camera.nearPlane;
  for (const double b : ends) {
    ShadowCascade c;
    c.nearMetres = a;
    c.farMetres = b;
    const double z = std::min(0.5 * (a + b) * (1.0 + k2), b);
    const double sphere = std::sqrt((b - z) * (b - z) + b * b * k2);
    // The map reaches a texel beyond the sphere on every side: the snapped centre is up to
    // 0.71 texel from the true one, and the sphere around it of this radius still holds the slice.
    const double radius = sphere * config.resolution / (config.resolution - 2.0);
    const double texel = 2.0 * radius / config.resolution;

    // Snap the centre to the texel grid across the light, in world coordinates (double).
    const glm::dvec3 world = camera.position + camera.front * z;
    const double x = glm::dot(world, right), y = glm::dot(world, up);
    const double dx = std::round(x / texel) * texel - x, dy = std::round(y / texel) * texel - y;
    const glm::dvec3 centre = camera.front * z + right * dx + up * dy;  // relative to the camera

    // Toward the sun the box reaches every caster up to casterTop above the lowest surface in
    // the sphere (the sea is drawn at 0 over drowned land, so nothing lower receives light).
    const double lowest = std::max(camera.position.y + centre.y - radius, 0.0);
    const double climb = std::max(0.0, casterTop - lowest);
    const double back = std::clamp(radius + climb / sun.y, radius, std::max(radius, kMostCasterReach));
    const glm::dmat4 view = lookAtMatrix(centre + sun * back, centre, up);
    const glm::dmat4 projection = glm::ortho(-radius, radius, -radius, radius, 0.0, back + radius);
    c.centre = glm::vec3(centre);
    c.radius = static_cast<float>(radius);
    c.texelMetres = static_cast<float>(texel);
    c.lightViewProjection = glm::mat4(projection * view);
    const glm::mat4 slice = perspectiveMatrix(camera.fovY, camera.aspect, static_cast<float>(a), static_cast<float>(b)) *
                            camera.rotationViewMatrix();
    const float seaLevel = static_cast<float>(-camera.position.y);
    c.casters = (Frustum(c.lightViewProjection) & Frustum(slice).above(seaLevel)).sweepingBoxes(glm::vec3(-sun), seaLevel);
    setup.cascades.push_back(c);
    a = b;
  }
  return setup;
}

glm::dvec3 shadowMapCoordinates(const ShadowCascade& cascade, int resolution, const glm::dvec3& relative) {
  const glm::dvec4 clip = glm::dmat4(cascade.lightViewProjection) * glm::dvec4(relative, 1.0);
  return {(clip.x * 0.5 + 0.5) * resolution, (clip.y * 0.5 + 0.5) * resolution, clip.z * 0.5 + 0.5};
}

}  // namespace sky
