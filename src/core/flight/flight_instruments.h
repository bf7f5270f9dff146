// The cockpit view's instruments, projected through the camera: a horizon line, a pitch ladder
// every 10 degrees and the flight-path marker (where the plane is going, which in the aero
// model is below the nose by the angle of attack). Positions are fractions of the view, x to
// the right and y down from the top left corner (0..1 inside it), so any renderer can draw them.
#pragma once

#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/math/camera.h"

namespace sky {

struct LadderRung {
  glm::dvec2 from, to;  // its ends in view fractions
  int degrees = 0;      // 0: the horizon; +10 above it, -10 below, ...
};

struct CockpitInstruments {
  std::vector<LadderRung> ladder;         // the horizon first, where in front of the camera
  std::optional<glm::dvec2> flightPath;   // none when the plane flies away from the view
};

// `velocity`: the plane's, world axes (m/s). Rungs every 10 degrees up to 80, 5 degrees either
// side of the camera's heading (the horizon 60 degrees either side).
CockpitInstruments cockpitInstruments(const Camera& camera, const glm::dvec3& velocity);

// Where a world direction falls in the view (fractions as above); none behind the camera.
std::optional<glm::dvec2> projectDirection(const Camera& camera, const glm::dvec3& direction);

}  // namespace sky
