// The atmosphere (atmosphere.h) baked for the renderer, on the CPU, for one sun direction,
// camera altitude and view distance (--air scattering): re-baked when the time of day changes,
// the camera climbs or sinks out of its altitude band, or the view distance changes.
//
// - A sky-view table (azimuth from the sun x elevation, finer near the horizon; below the level
//   the horizon's light, dimming slowly: what lies beyond the terrain's end), from which
//   the sky cube map is baked (clouds and the sun's disc on top; sky_cubemap.h).
// - The aerial perspective: the light scattered into the segment from the eye to a point
//   (RGB, a 3D table: azimuth from the sun x elevation x distance) and its transmittance
//   (RGB, a 2D table: elevation x distance; the path does not depend on the azimuth). The
//   terrain's shader looks them up per fragment (shaders/lit_surface.glsl, whose lookup
//   mirrors the mappings below).
// - The SkyState the lighting takes from the same model: the sun's colour is its transmittance
//   to the camera, the ambient the sky's irradiance on level ground, so the terrain, the
//   clouds and the sky are lit by one sun.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "core/sky/atmosphere.h"
#include "core/sky/sky_cubemap.h"
#include "core/sky/sky_model.h"

namespace sky {

struct AirTables {
  static constexpr int kSkyAzimuths = 48, kSkyElevations = 64;
  static constexpr int kAerialAzimuths = 32, kAerialElevations = 32, kAerialSlices = 32;

  glm::vec3 sunDirection{0.0f, 1.0f, 0.0f};
  double altitude = 0.0;  // metres above sea level the tables are for
  double distance = 0.0;  // metres the aerial perspective reaches (its last slice)

  // Sky view, linear radiance: `skyRayleigh` has its phase and the multiple scattering (and the
  // ground below the horizon) in; `skyMie` still needs miePhase of the angle to the sun.
  std::vector<glm::vec3> skyRayleigh, skyMie;  // kSkyAzimuths x kSkyElevations, azimuth fastest
  // Aerial perspective, RGBA floats (A = 1), x fastest: the in-scattered radiance,
  // kAerialAzimuths x kAerialElevations x kAerialSlices, and the transmittance,
  // kAerialElevations x kAerialSlices.
  std::vector<float> aerialInscatter, aerialTransmittance;

  // The eye's adaptation to the dark (darkAdaptation): 1 while the sun is up, more in the dusk
  // and at night. The sky's, the ambient's and the aerial perspective's radiance is shown this
  // many times brighter (the shader's exposure too: render/lighting.h).
  double exposure = 1.0;
  SkyState state;  // sun colour, ambient, horizon and zenith colours (display RGB) from the model
};

// The adaptation for a horizon of this mean radiance (per unit sun irradiance): 1 down to the
// sunset's light, then rising as the dusk darkens, to at most 400 at night.
double darkAdaptation(double horizonRadiance);

// Bakes the tables; `distance` is the view's reach in metres (the far plane).
AirTables bakeAirTables(const Atmosphere& atmosphere, const glm::vec3& sunDirection, double altitude, double distance);

// The clear sky's radiance along unit `direction`, from the sky-view table (bilinear).
glm::dvec3 tableSkyRadiance(const AirTables& tables, const Atmosphere& atmosphere, const glm::vec3& direction);
// The aerial perspective at `distance` metres along unit `direction`, from the tables as the
// shader reads them (trilinear): in-scattered radiance and transmittance.
PathLight tableAerial(const AirTables& tables, const glm::vec3& direction, double distance);

// The sky cube map: the clear sky in display colours, clouds lit by the model's sun and ambient,
// the sun's disc. `clouds` (bakeCloudCover, kept between bakes) saves most of the cost.
// `cloudsLitBy`, when given, lights the clouds instead of the tables' sun (the moon at night:
// core/sky/night.h's cloudLight).
SkyCubemap bakeAirCubemap(const AirTables& tables, const Atmosphere& atmosphere, const CloudCover* clouds = nullptr,
                          int size = 128, float cloudOpacity = kDefaultCloudOpacity, const SkyState* cloudsLitBy = nullptr);

// The tables' mappings, texel coordinates (0 .. n - 1) along each axis.
// Azimuth from the sun: 0 towards it, n - 1 away from it (the sky is symmetric about the sun's
// vertical plane).
double azimuthTexel(const glm::vec3& direction, const glm::vec3& sunDirection, int n);
// Elevation for the aerial perspective: sqrt-spaced either side of level (fine near the horizon).
double aerialElevationTexel(float directionY, int n);
// Distance: slice k holds (k + 1) / n of sqrt(distance / reach); below the first slice the
// light fades in from none. Returns the fractional slice (may be < 0) .
double aerialSliceTexel(double distance, double reach, int n);

}  // namespace sky
