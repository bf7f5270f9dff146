#include "core/sky/sky_model.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include "core/math/units.h"

namespace sky {

namespace {

constexpr double kTilt = 0.85;  // the noon sun stands about 62 degrees high
// The path's two axes: towards sunrise (east), and the direction the sun stands in at noon
// (south and up; not unit, so the sun climbs fast in the morning and lingers at noon).
const glm::dvec3 kSunrise(1.0, 0.0, 0.0);
const glm::dvec3 kNoon(0.0, std::sin(kTilt), std::cos(kTilt) * 0.6);

}  // namespace

glm::vec3 sunPath(double hours) {
  const double h = std::fmod(std::fmod(hours, 24.0) + 24.0, 24.0);
  const double angle = (h - 6.0) / 12.0 * kPi;  // 0 at sunrise, pi at sunset
  return glm::vec3(glm::normalize(std::cos(angle) * kSunrise + std::sin(angle) * kNoon));
}

glm::vec3 celestialPole() { return glm::vec3(glm::normalize(glm::cross(kNoon, kSunrise))); }

SkyState skyAt(double hours) {
  SkyState s;
  s.sunDirection = sunPath(hours);
  const float elevation = s.sunDirection.y;            // -1..1
  const float day = glm::smoothstep(-0.10f, 0.15f, elevation);  // 0 night, 1 day
  const float low = 1.0f - glm::smoothstep(0.0f, 0.35f, elevation);  // 1 near the horizon

  const glm::vec3 noonSun(1.0f, 0.97f, 0.90f), lowSun(1.0f, 0.62f, 0.32f);
  s.sunColour = glm::mix(lowSun, noonSun, 1.0f - low) * day;
  const glm::vec3 nightAmbient(0.05f, 0.06f, 0.10f), dayAmbient(0.30f, 0.34f, 0.40f);
  s.ambient = glm::mix(nightAmbient, dayAmbient, day);

  const glm::vec3 dayHorizon(0.66f, 0.78f, 0.90f), dayZenith(0.22f, 0.45f, 0.80f);
  const glm::vec3 duskHorizon(0.93f, 0.60f, 0.38f), duskZenith(0.25f, 0.30f, 0.52f);
  const glm::vec3 nightHorizon(0.05f, 0.07f, 0.12f), nightZenith(0.01f, 0.02f, 0.05f);
  const glm::vec3 horizon = glm::mix(dayHorizon, duskHorizon, low * day);
  const glm::vec3 zenith = glm::mix(dayZenith, duskZenith, low * day);
  s.horizonColour = glm::mix(nightHorizon, horizon, day);
  s.zenithColour = glm::mix(nightZenith, zenith, day);
  return s;
}

}  // namespace sky
