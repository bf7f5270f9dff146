// The lights of the airfields' runways, as a night approach sees them: white edge lights every
// 60 m along both edges, a green row across each threshold, and at each end an approach light
// system of white bars on the extended centre line out to 450 m (a crossbar at 300 m) with a
// sequenced flash running in towards the threshold twice a second. Positions in world metres; the
// renderer draws them as glowing points (render/runway_light_renderer.h).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/terrain/airfields.h"

namespace sky {

class Terrain;

struct RunwayLight {
  glm::dvec3 position{0.0};  // world, metres
  glm::vec3 colour{1.0f};    // display colour at full brightness
  float flash = -1.0f;       // the sequenced flash's phase in [0, 1); below 0: a steady light
};

namespace runway_light {
inline constexpr double kEdgeSpacing = 60.0;      // metres between edge lights
inline constexpr double kEdgeOutside = 1.5;       // metres outside the runway's edge
inline constexpr double kThresholdSpacing = 3.0;  // metres between a threshold's lights
inline constexpr double kApproachLength = 450.0;  // metres of approach lights beyond each end
inline constexpr double kApproachSpacing = 30.0;  // metres between their bars
inline constexpr double kCrossbar = 300.0;        // metres out: the crossbar
inline constexpr double kHeight = 0.4;            // metres above the ground a light stands
}  // namespace runway_light

// The lights of one airfield. The runway's lights stand on its level ground; the approach's on
// masts at the runway's level, or on the land where it is higher (`terrain`'s heights).
void runwayLights(const Airfield& field, const Terrain& terrain, std::vector<RunwayLight>& out);

// The lights of the airfields near the camera, made again only when the airfields change.
class RunwayLights {
 public:
  const std::vector<RunwayLight>& of(const std::vector<Airfield>& fields, const Terrain& terrain);
  int builds() const { return builds_; }  // how many times the lights were made (for the tests)

 private:
  std::vector<Airfield> fields_;
  std::vector<RunwayLight> lights_;
  int builds_ = 0;
};

}  // namespace sky
