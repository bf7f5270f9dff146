#include "core/sky/night.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include "core/math/units.h"

namespace sky {

namespace {

constexpr double kObliquity = 23.44 * kRadiansPerDegree;  // the ecliptic's tilt to the equator
// The full moon's light high in the sky, as the adapted eye sees it: dim and blue.
const glm::vec3 kFullMoonLight(0.25f, 0.29f, 0.40f);
// The moonlit sky's share of the moon's light that reaches level ground as ambient.
constexpr float kMoonSky = 0.4f;

float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

}  // namespace

Moon moonAt(double hours, double ageDays) {
  const double month = ageDays / kSynodicMonth;
  const double share = month - std::floor(month);  // 0 .. 1 of the month
  const double elongation = 2.0 * kPi * share;       // the moon's longitude from the sun's
  const double declination = std::asin(std::sin(kObliquity) * std::sin(elongation));
  // On the sun's path (a great circle: east at sunrise, the noon sun's direction a quarter on),
  // `elongation` behind the sun, then off the path towards the pole.
  const glm::dvec3 east(sunPath(6.0)), noon(sunPath(12.0)), sun(sunPath(hours));
  const double along = std::atan2(glm::dot(sun, noon), glm::dot(sun, east)) - elongation;
  const glm::dvec3 onPath = std::cos(along) * east + std::sin(along) * noon;
  const glm::dvec3 direction = std::cos(declination) * onPath + std::sin(declination) * glm::dvec3(celestialPole());
  Moon m;
  m.direction = glm::vec3(glm::normalize(direction));
  m.illuminated = static_cast<float>(0.5 * (1.0 - std::cos(elongation)));
  // A half moon looks more than half as bright as the full one to the eye; low, it dims through
  // the thick air near the horizon, and is gone below it.
  m.light = kFullMoonLight * std::pow(m.illuminated, 0.7f) * glm::smoothstep(-0.02f, 0.15f, m.direction.y);
  return m;
}

KeyLight keyLight(const SkyState& sun, const Moon& moon) {
  // The moon's light counts from the moment the sun is a little under the horizon, fully once
  // it is 6 degrees under (the end of the civil dusk): never two suns on the land at once.
  const float afterSunset = glm::smoothstep(-0.02f, -0.10f, sun.sunDirection.y);
  const glm::vec3 moonLight = moon.light * afterSunset;
  KeyLight k;
  k.ambient = sun.ambient + kMoonSky * moonLight;
  if (luminance(moonLight) > luminance(sun.sunColour)) {
    k.direction = moon.direction;
    k.colour = moonLight;
    k.moon = true;
  } else {
    k.direction = sun.sunDirection;
    k.colour = sun.sunColour;
  }
  return k;
}

SkyState cloudLight(const SkyState& sun, const Moon& moon) {
  const KeyLight key = keyLight(sun, moon);
  if (!key.moon) return sun;
  SkyState lit = sun;
  lit.sunDirection = key.direction;
  lit.sunColour = key.colour;
  lit.ambient = key.ambient;
  return lit;
}

float starVisibility(const glm::vec3& sunDirection) { return glm::smoothstep(-0.05f, -0.20f, sunDirection.y); }

glm::mat3 worldToStars(double hours) {
  const double turned = 2.0 * kPi * std::fmod(hours, 24.0) / 24.0;
  return glm::mat3(glm::rotate(glm::mat4(1.0f), static_cast<float>(turned), celestialPole()));
}

}  // namespace sky
