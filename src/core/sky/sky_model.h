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

// The sun's path alone: the unit direction towards it at `hours` (skyAt's sunDirection). Its
// path is the celestial equator of a mid-latitude place at the equinox (the date every time of
// day is taken at): a great circle through east and west, 62 degrees high at noon.
glm::vec3 sunPath(double hours);
// The north celestial pole the sky turns about (unit, 28 degrees up in the north): normal to the
// sun's path. Things on the sky (the moon, the stars) turn about it once a day, as the sun does.
glm::vec3 celestialPole();

}  // namespace sky
