#include "core/terrain/terrain_colour.h"

#include <glm/common.hpp>

namespace sky {

glm::vec3 terrainColour(float h, float steepness) {
  using namespace colours;
  // Water darkens with depth; each boundary blends over a few metres.
  glm::vec3 c = glm::mix(kDeepWater, kShallowWater, glm::smoothstep(-40.0f, 0.0f, h));
  c = glm::mix(c, kSand, glm::smoothstep(-0.5f, 0.5f, h));
  c = glm::mix(c, kGrass, glm::smoothstep(1.5f, 3.0f, h));
  c = glm::mix(c, kRock, glm::smoothstep(30.0f, 35.0f, h));
  c = glm::mix(c, kSnow, glm::smoothstep(50.0f, 55.0f, h));
  // Steep faces above the beach show bare rock (snow does not hold on cliffs either).
  const float cliff = glm::smoothstep(0.25f, 0.45f, steepness) * glm::smoothstep(2.0f, 6.0f, h);
  return glm::mix(c, kRock, cliff);
}

}  // namespace sky
