// Sun and sky colours for a time of day: one model read by the terrain's lighting, the fog
// (which must match the sky at the horizon) and the sky cube map.
#pragma once

#include <glm/vec3.hpp>

namespace sky {

struct SkyState {
  glm::vec3 sunDirection;  // unit, towards the sun (below the horizon at night)
  glm::vec3 sunColour;     // warm when low, neutral at noon, dark at night
  glm::vec3 ambient;       // faint blue-grey sky light
  glm::vec3 horizonColour; // the fog colour
  glm::vec3 zenithColour;
};

// `hours` in [0, 24): sunrise at 6, noon at 12, sunset at 18. The sun rises in the east (+x)
// and passes to the south (+z) at noon.
SkyState skyAt(double hours);

}  // namespace sky
