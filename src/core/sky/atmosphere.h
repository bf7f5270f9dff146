// A physically based atmosphere (no GL): single Rayleigh and Mie scattering with ozone
// absorption over a spherical Earth, plus an approximate multiple scattering (an isotropic
// second-order term summed as a geometric series, after Hillaire 2020), in the spirit of
// Bruneton & Neyret 2008 and Hillaire 2020. Radiance is per unit of sun irradiance (the sun's
// illuminance is 1), colours are linear RGB; displayColour() maps them to the screen.
//
// Geometry: the planet's centre is the origin of the atmosphere's frame, the camera stands
// `altitude` metres above sea level on the +y axis, directions are the world's (y up). The air
// is a spherical shell; the terrain's world is flat, so the ground a ray meets is the level
// plane at sea level (the tangent plane at the camera, within 0.8 km of the sphere at 100 km).
// Two tables are baked when an Atmosphere is made (a few ms): the transmittance to the top of
// the atmosphere and the multiple-scattering term, both by altitude and sun zenith angle.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace sky {

struct AtmosphereParams {
  double groundRadius = 6360e3, topRadius = 6460e3;  // metres
  glm::dvec3 rayleighScattering{5.802e-6, 13.558e-6, 33.1e-6};  // per metre at sea level (red, green, blue)
  double rayleighHeight = 8000.0;                               // scale height, metres
  double mieScattering = 3.996e-6, mieExtinction = 4.440e-6;   // per metre at sea level
  double mieHeight = 1200.0;
  double mieG = 0.8;                                            // forward scattering of the haze
  glm::dvec3 ozoneAbsorption{0.650e-6, 1.881e-6, 0.085e-6};     // per metre at its peak: the blue dusk
  double ozoneCentre = 25000.0, ozoneHalfWidth = 15000.0;      // a tent from 10 to 40 km
  double groundAlbedo = 0.1;  // the ground's, seen below the horizon and bouncing light back up
};

// Light gathered along a ray: `inscatter` (radiance reaching the eye) and `transmittance`.
struct PathLight {
  glm::dvec3 inscatter{0.0};
  glm::dvec3 transmittance{1.0};
};

// Where the light of a ray comes from, before the sun's direction enters through the phase
// functions: multiply `rayleigh` by rayleighPhase and `mie` by miePhase of the angle to the sun;
// `multiple` needs no phase (isotropic).
struct ScatterTerms {
  glm::dvec3 rayleigh{0.0}, mie{0.0}, multiple{0.0};
  glm::dvec3 transmittance{1.0};
};

double rayleighPhase(double cosAngle);
double miePhase(double cosAngle, double g);

class Atmosphere {
 public:
  explicit Atmosphere(const AtmosphereParams& params = {});
  const AtmosphereParams& params() const { return params_; }

  // Transmittance from `altitude` along a direction of cosine `cosZenith` to space; zero where
  // the ray hits the ground (the sun below the horizon).
  glm::dvec3 transmittanceToSpace(double altitude, double cosZenith) const;
  // The multiple-scattering term at `altitude` for a sun at cosine `cosSunZenith` (per metre
  // of scattering coefficient).
  glm::dvec3 multipleScattering(double altitude, double cosSunZenith) const;

  // Integrates from the camera at `altitude` along unit `direction` for `distance` metres (or
  // to the ground or space, whichever comes first, with `distance` < 0), towards unit
  // `sunDirection`. `slices` > 1 records the terms at distance * (i / slices)^2, i = 1..slices
  // (the aerial-perspective table's slices) into `out` (sized `slices`); else only the end.
  void integrate(double altitude, const glm::dvec3& direction, const glm::dvec3& sunDirection, double distance,
                 int steps, std::vector<ScatterTerms>& out, int slices = 1) const;

  // The sky's radiance along `direction`; below the level, the light from the level ground at sea
  // level where the ray meets it (the flat world of the terrain, which reaches the horizon; the
  // sky at the view's edge must look like more of it), through the air.
  glm::dvec3 skyRadiance(double altitude, const glm::dvec3& direction, const glm::dvec3& sunDirection) const;
  // Metres from `altitude` along `direction` to the level ground at sea level; -1: never.
  double groundDistance(double altitude, const glm::dvec3& direction) const;
  // The sun's light off that ground, seen through `transmittance` (the path's); zero above the level.
  glm::dvec3 groundLight(const glm::dvec3& direction, const glm::dvec3& sunDirection, const glm::dvec3& transmittance) const;
  // Aerial perspective: the light scattered into a segment of `distance` metres, and its transmittance.
  PathLight aerial(double altitude, const glm::dvec3& direction, const glm::dvec3& sunDirection, double distance) const;

  // Where a ray leaves the atmosphere or meets the ground (metres; negative: never).
  double distanceToSpace(double radius, double cosZenith) const;
  double distanceToGround(double radius, double cosZenith) const;

 private:
  struct Medium {
    glm::dvec3 rayleigh, extinction;
    double mie;
  };
  Medium mediumAt(double altitude) const;
  void bakeTransmittance();
  void bakeMultipleScattering();

  AtmosphereParams params_;
  std::vector<glm::dvec3> transmittance_;  // kTransmittanceW x kTransmittanceH
  std::vector<glm::dvec3> multiple_;       // kMultipleW x kMultipleH
};

// The display mapping, radiance (per unit sun irradiance) to the screen: 1 - exp(-exposure * L),
// then the power 1 / gamma (the same as shaders/lit_surface.glsl's, which composites the lit
// terrain in the same space: lit^gamma * transmittance + 1 - exp(-exposure * in-scattered)).
inline constexpr double kAirExposure = 18.0, kAirGamma = 1.6;
glm::vec3 displayColour(const glm::dvec3& radiance);
// A linear colour (a transmittance, an irradiance) in the display's space: its power 1 / gamma.
glm::vec3 displayGamma(const glm::dvec3& linear);

}  // namespace sky
