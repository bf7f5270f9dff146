// The cockpit view's instruments, projected through the camera: a horizon line, a pitch ladder
// every 10 degrees and the flight-path marker (where the plane is going, which in the aero
// model is below the nose by the angle of attack). Positions are fractions of the view, x to
// the right and y down from the top left corner (0..1 inside it), so any renderer can draw them.
// Below them, the panel's dials: airspeed, attitude, altimeter, heading, vertical speed.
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

// The cockpit panel's five dials (drawn by the HUD, hud.cpp), from the flight's figures. Needle
// angles are in radians clockwise from straight up, as on a clock's face.
struct PanelDials {
  double airspeed = 0;                // 0 at 0 m/s, 300 degrees round at kPanelTopSpeed
  double altitudeHundreds = 0;        // the altimeter's long hand: a turn per 1000 m
  double altitudeThousands = 0;       // its short hand: a turn per 10000 m
  double verticalSpeed = 0;           // level at 9 o'clock; climbing turns it up, 170 degrees at +-10 m/s
  double compassDegrees = 0;          // the heading card: 0 north, 90 east (the view's heading 0 is east)
  double horizonRoll = 0;             // the attitude ball's horizon, turned with the bank (radians, right wing down > 0)
  double horizonDrop = 0;             // and moved down by the pitch: a fraction of the dial's radius (+-0.9 at most)
};
inline constexpr double kPanelTopSpeed = 100.0;  // m/s: the airspeed dial's last mark
// Where the vertical speed dial points for `metresPerSecond` (its needle and its marks).
double verticalSpeedAngle(double metresPerSecond);
// The compass heading (0 north, 90 east, 0..360) of the flight's heading in degrees (0 east, 90 south).
double compassHeading(double headingDeg);
PanelDials panelDials(double speed, double altitude, double verticalSpeed, double headingDeg, double pitchDeg, double rollDeg);

// Where a world direction falls in the view (fractions as above); none behind the camera.
std::optional<glm::dvec2> projectDirection(const Camera& camera, const glm::dvec3& direction);

}  // namespace sky
