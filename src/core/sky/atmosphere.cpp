#include "core/sky/atmosphere.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include "core/math/units.h"

namespace sky {

namespace {


// Transmittance table: x the distance to space along the ray between its shortest and longest
// (Bruneton's mapping: fine near the horizon), y the altitude (as the distance to the horizon).
constexpr int kTransmittanceW = 128, kTransmittanceH = 32, kTransmittanceSteps = 40;
// Multiple scattering table: x the sun's cosine of zenith angle -1..1, y the altitude.
constexpr int kMultipleW = 16, kMultipleH = 16, kMultipleDirections = 32, kMultipleSteps = 20;

glm::dvec3 expNeg(const glm::dvec3& v) { return {std::exp(-v.x), std::exp(-v.y), std::exp(-v.z)}; }

// Bilinear lookup of a w x h table at fractional texel coordinates (clamped to the edges).
glm::dvec3 bilinear(const std::vector<glm::dvec3>& table, int w, int h, double x, double y) {
  x = std::clamp(x, 0.0, w - 1.0);
  y = std::clamp(y, 0.0, h - 1.0);
  const int x0 = std::min(static_cast<int>(x), w - 2), y0 = std::min(static_cast<int>(y), h - 2);
  const double fx = x - x0, fy = y - y0;
  const auto at = [&](int i, int j) { return table[static_cast<std::size_t>(j) * w + i]; };
  return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), fx), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}

// Evenly spread unit directions (a Fibonacci sphere).
glm::dvec3 sphereDirection(int i, int n) {
  const double y = 1.0 - 2.0 * (i + 0.5) / n, ring = std::sqrt(std::max(0.0, 1.0 - y * y));
  const double a = i * kPi * (3.0 - std::sqrt(5.0));
  return {ring * std::cos(a), y, ring * std::sin(a)};
}

}  // namespace

double rayleighPhase(double c) { return 3.0 / (16.0 * kPi) * (1.0 + c * c); }

double miePhase(double c, double g) {
  // Cornette-Shanks: Henyey-Greenstein's lobe with Rayleigh's (1 + c^2), normalised.
  const double g2 = g * g, denominator = std::pow(std::max(1.0 + g2 - 2.0 * g * c, 1e-9), 1.5);
  return 3.0 / (8.0 * kPi) * (1.0 - g2) * (1.0 + c * c) / ((2.0 + g2) * denominator);
}

glm::vec3 displayGamma(const glm::dvec3& linear) {
  return glm::vec3(glm::pow(glm::clamp(linear, glm::dvec3(0.0), glm::dvec3(1.0)), glm::dvec3(1.0 / kAirGamma)));
}

glm::vec3 displayColour(const glm::dvec3& radiance) {
  return displayGamma(1.0 - expNeg(kAirExposure * glm::max(radiance, glm::dvec3(0.0))));
}

Atmosphere::Atmosphere(const AtmosphereParams& params) : params_(params) {
  bakeTransmittance();
  bakeMultipleScattering();
}

Atmosphere::Medium Atmosphere::mediumAt(double altitude) const {
  const double h = std::max(altitude, 0.0);
  const double rayleigh = std::exp(-h / params_.rayleighHeight), mie = std::exp(-h / params_.mieHeight);
  const double ozone = std::max(0.0, 1.0 - std::fabs(h - params_.ozoneCentre) / params_.ozoneHalfWidth);
  Medium m;
  m.rayleigh = params_.rayleighScattering * rayleigh;
  m.mie = params_.mieScattering * mie;
  m.extinction = m.rayleigh + params_.mieExtinction * mie + params_.ozoneAbsorption * ozone;
  return m;
}

double Atmosphere::distanceToSpace(double r, double mu) const {
  const double disc = r * r * (mu * mu - 1.0) + params_.topRadius * params_.topRadius;
  return std::max(0.0, -r * mu + std::sqrt(std::max(disc, 0.0)));
}

double Atmosphere::distanceToGround(double r, double mu) const {
  if (mu >= 0.0) return -1.0;
  const double disc = r * r * (mu * mu - 1.0) + params_.groundRadius * params_.groundRadius;
  if (disc < 0.0) return -1.0;
  return std::max(0.0, -r * mu - std::sqrt(disc));
}

void Atmosphere::bakeTransmittance() {
  const double rg = params_.groundRadius, rt = params_.topRadius;
  const double horizon = std::sqrt(rt * rt - rg * rg);
  transmittance_.resize(static_cast<std::size_t>(kTransmittanceW) * kTransmittanceH);
  for (int j = 0; j < kTransmittanceH; ++j) {
    const double rho = horizon * j / (kTransmittanceH - 1.0), r = std::sqrt(rho * rho + rg * rg);
    const double dMin = rt - r, dMax = rho + horizon;
    for (int i = 0; i < kTransmittanceW; ++i) {
      const double d = dMin + (dMax - dMin) * i / (kTransmittanceW - 1.0);
      const double mu = d <= 0.0 ? 1.0 : std::clamp((horizon * horizon - rho * rho - d * d) / (2.0 * r * d), -1.0, 1.0);
      const double length = distanceToSpace(r, mu), dt = length / kTransmittanceSteps;
      glm::dvec3 depth(0.0);
      for (int s = 0; s < kTransmittanceSteps; ++s) {
        const double t = (s + 0.5) * dt;
        depth += mediumAt(std::sqrt(r * r + t * t + 2.0 * r * mu * t) - rg).extinction * dt;
      }
      transmittance_[static_cast<std::size_t>(j) * kTransmittanceW + i] = expNeg(depth);
    }
  }
}

glm::dvec3 Atmosphere::transmittanceToSpace(double altitude, double mu) const {
  const double rg = params_.groundRadius, rt = params_.topRadius;
  const double r = std::clamp(rg + altitude, rg, rt);
  // The planet's shadow, softened over the sun's disc (about 0.27 degrees either way).
  const double horizonMu = -std::sqrt(std::max(0.0, 1.0 - (rg / r) * (rg / r)));
  const double lit = glm::smoothstep(horizonMu - 0.0047, horizonMu + 0.0047, mu);
  if (lit <= 0.0) return glm::dvec3(0.0);
  mu = std::max(mu, horizonMu + 0.0047);  // looked up just above the horizon
  const double horizon = std::sqrt(rt * rt - rg * rg), rho = std::sqrt(std::max(r * r - rg * rg, 0.0));
  const double dMin = rt - r, dMax = rho + horizon, d = distanceToSpace(r, mu);
  const double x = dMax > dMin ? (d - dMin) / (dMax - dMin) : 0.0;
  return lit * bilinear(transmittance_, kTransmittanceW, kTransmittanceH, x * (kTransmittanceW - 1), rho / horizon * (kTransmittanceH - 1));
}

void Atmosphere::bakeMultipleScattering() {
  // Hillaire 2020, section 5.5: the light scattered twice with an isotropic phase, L2, and the
  // fraction f of light a point re-scatters to itself; all orders sum to L2 / (1 - f).
  const double rg = params_.groundRadius, top = params_.topRadius - rg;
  const double isotropic = 1.0 / (4.0 * kPi);
  multiple_.resize(static_cast<std::size_t>(kMultipleW) * kMultipleH);
  for (int j = 0; j < kMultipleH; ++j) {
    const double altitude = std::min(top * j / (kMultipleH - 1.0), top - 1.0), r = rg + altitude;
    for (int i = 0; i < kMultipleW; ++i) {
      const double muSun = -1.0 + 2.0 * i / (kMultipleW - 1.0);
      const glm::dvec3 sun(std::sqrt(std::max(0.0, 1.0 - muSun * muSun)), muSun, 0.0), origin(0.0, r, 0.0);
      glm::dvec3 second(0.0), fraction(0.0);
      for (int k = 0; k < kMultipleDirections; ++k) {
        const glm::dvec3 dir = sphereDirection(k, kMultipleDirections);
        const double ground = distanceToGround(r, dir.y);
        const double length = ground >= 0.0 ? ground : distanceToSpace(r, dir.y), dt = length / kMultipleSteps;
        glm::dvec3 through(1.0);
        for (int s = 0; s < kMultipleSteps; ++s) {
          const glm::dvec3 p = origin + dir * ((s + 0.5) * dt);
          const double pr = glm::length(p);
          const Medium m = mediumAt(pr - rg);
          const glm::dvec3 scattering = m.rayleigh + m.mie;
          const glm::dvec3 step = expNeg(m.extinction * dt), absorbed = (1.0 - step) / m.extinction;
          second += through * scattering * transmittanceToSpace(pr - rg, glm::dot(p, sun) / pr) * isotropic * absorbed;
          fraction += through * scattering * absorbed;
          through *= step;
        }
        if (ground >= 0.0) {
          const glm::dvec3 p = origin + dir * ground;
          const double muGround = glm::dot(glm::normalize(p), sun);
          second += through * transmittanceToSpace(0.0, muGround) * std::max(muGround, 0.0) * params_.groundAlbedo / kPi;
        }
      }
      second /= kMultipleDirections;
      fraction /= kMultipleDirections;  // (1 / 4 pi) times the integral over the sphere
      multiple_[static_cast<std::size_t>(j) * kMultipleW + i] = second / (1.0 - glm::min(fraction, glm::dvec3(0.99)));
    }
  }
}

glm::dvec3 Atmosphere::multipleScattering(double altitude, double muSun) const {
  const double top = params_.topRadius - params_.groundRadius;
  return bilinear(multiple_, kMultipleW, kMultipleH, (std::clamp(muSun, -1.0, 1.0) + 1.0) * 0.5 * (kMultipleW - 1),
                  std::clamp(altitude / top, 0.0, 1.0) * (kMultipleH - 1));
}

void Atmosphere::integrate(double altitude, const glm::dvec3& direction, const glm::dvec3& sunDirection, double distance,
                           int steps, std::vector<ScatterTerms>& out, int slices) const {
  const double rg = params_.groundRadius;
  const double r = rg + std::clamp(altitude, 0.0, params_.topRadius - rg - 1.0);
  const glm::dvec3 origin(0.0, r, 0.0);
  const double ground = distanceToGround(r, direction.y);
  const double end = ground >= 0.0 ? ground : distanceToSpace(r, direction.y);
  const double length = distance >= 0.0 ? distance : end;
  slices = std::max(slices, 1);
  const int perSlice = std::max(1, steps / slices), total = perSlice * slices;
  out.assign(static_cast<std::size_t>(slices), ScatterTerms{});
  ScatterTerms sum;
  // Steps spread as (i / total)^2: short near the eye, where the aerial perspective is looked
  // at closely, long far out; slice k ends where step (k + 1) * perSlice does.
  double t0 = 0.0;
  for (int i = 1; i <= total; ++i) {
    const double f = static_cast<double>(i) / total, t1 = std::min(length * f * f, end);
    const double dt = t1 - t0;
    if (dt > 0.0) {
      const glm::dvec3 p = origin + direction * (0.5 * (t0 + t1));
      const double pr = glm::length(p), h = pr - rg, muSun = glm::dot(p, sunDirection) / pr;
      const Medium m = mediumAt(h);
      const glm::dvec3 sun = transmittanceToSpace(h, muSun);
      const glm::dvec3 step = expNeg(m.extinction * dt), absorbed = sum.transmittance * (1.0 - step) / m.extinction;
      sum.rayleigh += absorbed * m.rayleigh * sun;
      sum.mie += absorbed * m.mie * sun;
      sum.multiple += absorbed * (m.rayleigh + m.mie) * multipleScattering(h, muSun);
      sum.transmittance *= step;
    }
    t0 = std::max(t0, t1);
    if (i % perSlice == 0) out[static_cast<std::size_t>(i / perSlice - 1)] = sum;
  }
}

double Atmosphere::groundDistance(double altitude, const glm::dvec3& direction) const {
  return direction.y < 0.0 ? std::max(altitude, 0.0) / -direction.y : -1.0;
}

glm::dvec3 Atmosphere::skyRadiance(double altitude, const glm::dvec3& direction, const glm::dvec3& sunDirection) const {
  std::vector<ScatterTerms> terms;
  integrate(altitude, direction, sunDirection, groundDistance(altitude, direction), 40, terms);
  const ScatterTerms& s = terms.front();
  const double c = glm::dot(direction, sunDirection);
  const glm::dvec3 radiance = s.rayleigh * rayleighPhase(c) + s.mie * miePhase(c, params_.mieG) + s.multiple;
  return radiance + groundLight(direction, sunDirection, s.transmittance);
}

glm::dvec3 Atmosphere::groundLight(const glm::dvec3& direction, const glm::dvec3& sunDirection,
                                   const glm::dvec3& transmittance) const {
  if (direction.y >= 0.0) return glm::dvec3(0.0);
  const double mu = sunDirection.y;  // on the level ground
  return transmittance * transmittanceToSpace(0.0, mu) * std::max(mu, 0.0) * params_.groundAlbedo / kPi;
}

PathLight Atmosphere::aerial(double altitude, const glm::dvec3& direction, const glm::dvec3& sunDirection,
                             double distance) const {
  std::vector<ScatterTerms> terms;
  integrate(altitude, direction, sunDirection, distance, 32, terms);
  const ScatterTerms& s = terms.front();
  const double c = glm::dot(direction, sunDirection);
  return {s.rayleigh * rayleighPhase(c) + s.mie * miePhase(c, params_.mieG) + s.multiple, s.transmittance};
}

}  // namespace sky
