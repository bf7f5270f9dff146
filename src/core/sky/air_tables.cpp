#include "core/sky/air_tables.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include "core/math/units.h"

namespace sky {

namespace {

constexpr int kSkySteps = 24;
// A faint night sky (starlight and airglow), linear radiance: a millionth of the day's, which
// the eye's adaptation (below) shows as a dark blue.
const glm::dvec3 kNightRadiance(0.6e-6, 0.9e-6, 2.4e-6);
// The eye's adaptation to the dark: as the horizon's light falls below its light at sunset the
// sky, the air and the ambient are shown brighter, by (sunset's light / the light) to this power
// (the eye follows the dusk only part of the way down), at most kMaxAdaptation times.
constexpr double kSunsetHorizon = 1.0e-2, kAdaptationPower = 0.7, kMaxAdaptation = 400.0;
// The ambient light is the sky's irradiance plus what the terrain round about bounces back up:
// this fraction of the light (sun and sky) on level ground.
constexpr double kAmbientBounce = 0.15;

// The sun's bearing on the ground plane (east where it stands at the zenith).
glm::dvec2 sunBearing(const glm::vec3& sun) {
  const glm::dvec2 flat(sun.x, sun.z);
  const double length = glm::length(flat);
  return length > 1e-6 ? flat / length : glm::dvec2(1.0, 0.0);
}

// The direction at `azimuth` radians from the sun's bearing and `elevation` radians.
glm::dvec3 directionAt(const glm::vec3& sun, double azimuth, double elevation) {
  const glm::dvec2 b = sunBearing(sun);
  const double c = std::cos(azimuth), s = std::sin(azimuth);
  const glm::dvec2 flat(c * b.x - s * b.y, s * b.x + c * b.y);
  return {std::cos(elevation) * flat.x, std::sin(elevation), std::cos(elevation) * flat.y};
}

// Both tables' elevation axis: sqrt-spaced either side of level (the flat world's horizon),
// fine where the sky changes fastest.
double elevationFromTexel(double v) {
  const double s = 2.0 * v - 1.0;
  return (s >= 0.0 ? 1.0 : -1.0) * 0.5 * kPi * s * s;
}

double texelFromElevation(double e) { return 0.5 + 0.5 * (e >= 0.0 ? 1.0 : -1.0) * std::sqrt(std::fabs(e) / (0.5 * kPi)); }

glm::dvec3 bilinear(const std::vector<glm::vec3>& table, int w, int h, double x, double y) {
  x = std::clamp(x, 0.0, w - 1.0);
  y = std::clamp(y, 0.0, h - 1.0);
  const int x0 = std::min(static_cast<int>(x), w - 2), y0 = std::min(static_cast<int>(y), h - 2);
  const double fx = x - x0, fy = y - y0;
  const auto at = [&](int i, int j) { return glm::dvec3(table[static_cast<std::size_t>(j) * w + i]); };
  return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), fx), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}

// Linear interpolation in an RGBA float table of dims[0] x dims[1] x dims[2] (x fastest).
glm::dvec3 trilinear(const std::vector<float>& table, const int dims[3], const double at[3]) {
  int i0[3];
  double f[3];
  for (int k = 0; k < 3; ++k) {
    const double x = std::clamp(at[k], 0.0, dims[k] - 1.0);
    i0[k] = dims[k] > 1 ? std::min(static_cast<int>(x), dims[k] - 2) : 0;
    f[k] = dims[k] > 1 ? x - i0[k] : 0.0;
  }
  glm::dvec3 sum(0.0);
  for (int corner = 0; corner < 8; ++corner) {
    double weight = 1.0;
    std::size_t index = 0, stride = 1;
    for (int k = 0; k < 3; ++k) {
      const int bit = (corner >> k) & 1;
      if (dims[k] == 1 && bit) weight = 0.0;
      weight *= bit ? f[k] : 1.0 - f[k];
      index += static_cast<std::size_t>(std::min(i0[k] + bit, dims[k] - 1)) * stride;
      stride *= static_cast<std::size_t>(dims[k]);
    }
    if (weight > 0.0) sum += weight * glm::dvec3(table[index * 4], table[index * 4 + 1], table[index * 4 + 2]);
  }
  return sum;
}

}  // namespace

double azimuthTexel(const glm::vec3& direction, const glm::vec3& sunDirection, int n) {
  const glm::dvec2 flat(direction.x, direction.z);
  const double length = glm::length(flat);
  const double c = length > 1e-6 ? glm::dot(flat / length, sunBearing(sunDirection)) : 1.0;
  return std::acos(std::clamp(c, -1.0, 1.0)) / kPi * (n - 1);
}

double aerialElevationTexel(float y, int n) {
  return texelFromElevation(std::asin(std::clamp(static_cast<double>(y), -1.0, 1.0))) * (n - 1);
}

double aerialSliceTexel(double distance, double reach, int n) {
  return std::sqrt(std::clamp(distance / reach, 0.0, 1.0)) * n - 1.0;
}

AirTables bakeAirTables(const Atmosphere& air, const glm::vec3& sunDirection, double altitude, double distance) {
  AirTables t;
  t.sunDirection = glm::normalize(sunDirection);
  t.altitude = std::max(altitude, 0.0);
  t.distance = std::max(distance, 1.0);
  const glm::dvec3 sun(t.sunDirection);
  const double g = air.params().mieG;
  std::vector<ScatterTerms> terms;

  // Sky view.
  const int sw = AirTables::kSkyAzimuths, sh = AirTables::kSkyElevations;
  t.skyRayleigh.resize(static_cast<std::size_t>(sw) * sh);
  t.skyMie.resize(t.skyRayleigh.size());
  // Above the level, the sky. Below it (seen only beyond the terrain's end), the horizon's own
  // light, dimming slowly downwards, as the gradient sky's haze does: the terrain's far edge,
  // blended into the sky behind it, meets the horizon's colour, so the world's end never shows.
  const int level = sh / 2;  // the first row at or above the level
  for (int j = level; j < sh; ++j) {
    const double elevation = std::max(elevationFromTexel(static_cast<double>(j) / (sh - 1)), 1e-4);
    for (int i = 0; i < sw; ++i) {
      const glm::dvec3 dir = directionAt(t.sunDirection, kPi * i / (sw - 1), elevation);
      air.integrate(t.altitude, dir, sun, -1.0, kSkySteps, terms);
      const ScatterTerms& s = terms.front();
      t.skyRayleigh[static_cast<std::size_t>(j) * sw + i] = glm::vec3(s.rayleigh * rayleighPhase(glm::dot(dir, sun)) + s.multiple);
      t.skyMie[static_cast<std::size_t>(j) * sw + i] = glm::vec3(s.mie);
    }
  }
  for (int j = 0; j < level; ++j) {
    const double below = -std::sin(elevationFromTexel(static_cast<double>(j) / (sh - 1)));
    const float dim = static_cast<float>(1.0 - 0.3 * glm::smoothstep(0.0, 1.0, below));
    for (int i = 0; i < sw; ++i) {
      t.skyRayleigh[static_cast<std::size_t>(j) * sw + i] = dim * t.skyRayleigh[static_cast<std::size_t>(level) * sw + i];
      t.skyMie[static_cast<std::size_t>(j) * sw + i] = dim * t.skyMie[static_cast<std::size_t>(level) * sw + i];
    }
  }

  // Aerial perspective.
  const int aw = AirTables::kAerialAzimuths, ah = AirTables::kAerialElevations, ad = AirTables::kAerialSlices;
  t.aerialInscatter.assign(static_cast<std::size_t>(aw) * ah * ad * 4, 1.0f);
  t.aerialTransmittance.assign(static_cast<std::size_t>(ah) * ad * 4, 1.0f);
  for (int j = 0; j < ah; ++j) {
    const double elevation = elevationFromTexel(static_cast<double>(j) / (ah - 1));
    for (int i = 0; i < aw; ++i) {
      const glm::dvec3 dir = directionAt(t.sunDirection, kPi * i / (aw - 1), elevation);
      air.integrate(t.altitude, dir, sun, t.distance, 2 * ad, terms, ad);
      const double c = glm::dot(dir, sun), phaseR = rayleighPhase(c), phaseM = miePhase(c, g);
      for (int k = 0; k < ad; ++k) {
        const ScatterTerms& s = terms[static_cast<std::size_t>(k)];
        const glm::dvec3 light = s.rayleigh * phaseR + s.mie * phaseM + s.multiple + kNightRadiance * (1.0 - s.transmittance);
        float* out = &t.aerialInscatter[((static_cast<std::size_t>(k) * ah + j) * aw + i) * 4];
        out[0] = static_cast<float>(light.r);
        out[1] = static_cast<float>(light.g);
        out[2] = static_cast<float>(light.b);
        if (i == 0) {
          float* through = &t.aerialTransmittance[(static_cast<std::size_t>(k) * ah + j) * 4];
          through[0] = static_cast<float>(s.transmittance.r);
          through[1] = static_cast<float>(s.transmittance.g);
          through[2] = static_cast<float>(s.transmittance.b);
        }
      }
    }
  }

  // The lighting: the sun as it reaches the camera; the ambient from the sky's irradiance on
  // level ground (the upper hemisphere, cosine-weighted).
  SkyState& state = t.state;
  state.sunDirection = t.sunDirection;
  state.sunColour = displayGamma(air.transmittanceToSpace(t.altitude, sun.y));
  glm::dvec3 horizonSky(0.0);
  constexpr int kAround = 16, kUp = 8;
  for (int a = 0; a < kAround; ++a) {
    horizonSky += tableSkyRadiance(t, air, glm::vec3(directionAt(t.sunDirection, (a + 0.5) / kAround * 2.0 * kPi, 0.01)));
  }
  horizonSky /= static_cast<double>(kAround);
  t.exposure = darkAdaptation((horizonSky.r + horizonSky.g + horizonSky.b) / 3.0);
  glm::dvec3 irradiance(0.0);
  for (int a = 0; a < kAround; ++a) {
    for (int e = 0; e < kUp; ++e) {
      const double elevation = (e + 0.5) / kUp * 0.5 * kPi, azimuth = (a + 0.5) / kAround * 2.0 * kPi;
      const glm::vec3 dir(directionAt(t.sunDirection, azimuth, elevation));
      irradiance += tableSkyRadiance(t, air, dir) * std::sin(elevation) * std::cos(elevation) * (0.5 * kPi / kUp) * (2.0 * kPi / kAround);
    }
  }
  const glm::dvec3 onGround = irradiance + air.transmittanceToSpace(t.altitude, sun.y) * std::max(sun.y, 0.0);
  state.ambient = displayGamma(t.exposure * (irradiance + kAmbientBounce * onGround));
  state.horizonColour = displayColour(t.exposure * horizonSky);
  state.zenithColour = displayColour(t.exposure * tableSkyRadiance(t, air, glm::vec3(0.0f, 1.0f, 0.0f)));
  return t;
}

double darkAdaptation(double horizonRadiance) {
  return std::clamp(std::pow(kSunsetHorizon / std::max(horizonRadiance, 1e-12), kAdaptationPower), 1.0, kMaxAdaptation);
}

glm::dvec3 tableSkyRadiance(const AirTables& t, const Atmosphere& air, const glm::vec3& direction) {
  const int sw = AirTables::kSkyAzimuths, sh = AirTables::kSkyElevations;
  const glm::vec3 d = glm::normalize(direction);
  const double x = azimuthTexel(d, t.sunDirection, sw);
  const double y = texelFromElevation(std::asin(std::clamp(static_cast<double>(d.y), -1.0, 1.0))) * (sh - 1);
  const double c = glm::dot(glm::dvec3(d), glm::dvec3(t.sunDirection));
  return bilinear(t.skyRayleigh, sw, sh, x, y) + bilinear(t.skyMie, sw, sh, x, y) * miePhase(c, air.params().mieG) +
         kNightRadiance;
}

PathLight tableAerial(const AirTables& t, const glm::vec3& direction, double distance) {
  const glm::vec3 d = glm::normalize(direction);
  const int aw = AirTables::kAerialAzimuths, ah = AirTables::kAerialElevations, ad = AirTables::kAerialSlices;
  const double slice = aerialSliceTexel(distance, t.distance, ad);
  const double near = std::clamp(slice + 1.0, 0.0, 1.0);  // below the first slice: fades in from nothing
  const double at[3] = {azimuthTexel(d, t.sunDirection, aw), aerialElevationTexel(d.y, ah), std::max(slice, 0.0)};
  const int dims[3] = {aw, ah, ad};
  const double at2[3] = {at[1], at[2], 0.0};
  const int dims2[3] = {ah, ad, 1};
  PathLight p;
  p.inscatter = trilinear(t.aerialInscatter, dims, at) * near;
  p.transmittance = glm::mix(glm::dvec3(1.0), trilinear(t.aerialTransmittance, dims2, at2), near);
  return p;
}

SkyCubemap bakeAirCubemap(const AirTables& t, const Atmosphere& air, const CloudCover* clouds, int size, float cloudOpacity,
                          const SkyState* cloudsLitBy) {
  const SkyState& lit = cloudsLitBy ? *cloudsLitBy : t.state;
  // The sky view once more in display colours, the haze's phase applied at each texel: the cube
  // map's texels then interpolate it (its texels are about as coarse as the cube's near the
  // horizon, finer than the halo round the sun).
  const int sw = AirTables::kSkyAzimuths, sh = AirTables::kSkyElevations;
  std::vector<glm::vec3> display(t.skyRayleigh.size());
  for (int j = 0; j < sh; ++j) {
    const double elevation = elevationFromTexel(static_cast<double>(j) / (sh - 1));
    for (int i = 0; i < sw; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * sw + i;
      const glm::dvec3 dir = directionAt(t.sunDirection, kPi * i / (sw - 1), elevation);
      const double c = glm::dot(dir, glm::dvec3(t.sunDirection));
      display[k] = displayColour(t.exposure * (glm::dvec3(t.skyRayleigh[k]) +
                                               glm::dvec3(t.skyMie[k]) * miePhase(c, air.params().mieG) + kNightRadiance));
    }
  }
  return bakeSkyCubemap(
      [&](const glm::vec3& d, float cover) {
        const double x = azimuthTexel(d, t.sunDirection, sw);
        const double y = texelFromElevation(std::asin(std::clamp(static_cast<double>(d.y), -1.0, 1.0))) * (sh - 1);
        const glm::vec3 clear(bilinear(display, sw, sh, x, y));
        return d.y > 0.0f ? withCloudsAndSun(lit, d, clear, cover, cloudOpacity, 0.0f) : clear;
      },
      size, clouds, cloudOpacity);
}

}  // namespace sky
