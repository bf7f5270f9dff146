// The landing hint of the pilot's HUD: which end of a runway to land on, and where the plane is
// against the approach to it, a kGlidePathDegrees path down the extended centre line to the
// threshold. The end chosen is the one flown most nearly along the plane's heading, so the hint
// never asks for a turn of more than a right angle to line up.
#pragma once

#include <glm/vec3.hpp>

#include "core/terrain/airfields.h"

namespace sky {

inline constexpr double kGlidePathDegrees = 3.0;
// Metres from the threshold within which the HUD shows the hint.
inline constexpr double kApproachHintReach = 12000.0;

struct Approach {
  int runwayNumber = 0;         // the end landed on, 1..36: its compass heading in tens of degrees
  double distance = 0.0;        // metres over the ground to its threshold
  double toThreshold = 0.0;     // metres before it along the extended centre line (< 0: past it)
  double offCentreline = 0.0;   // metres right (+) or left (-) of the centre line, facing the landing
  double aboveGlidePath = 0.0;  // metres above (+) or below (-) the glide path at this distance
  double turnDegrees = 0.0;     // the turn onto a track that joins the centre line: + right, -180..180
};

// `position`: the plane's (world metres); `headingDegrees`: its compass heading (0 north, 90 east).
Approach approachTo(const Airfield& field, const glm::dvec3& position, double headingDegrees);

}  // namespace sky
