// What the shaders need to light and fog the scene; derived from the time of day by the app.
#pragma once

#include <glm/vec3.hpp>

namespace sky {

struct Lighting {
  glm::vec3 sunDirection{0.4f, 0.6f, 0.2f};  // unit vector towards the sun
  glm::vec3 sunColour{1.0f, 0.97f, 0.9f};
  glm::vec3 ambient{0.28f, 0.32f, 0.38f};    // faint blue-grey sky light
  glm::vec3 fogColour{0.62f, 0.74f, 0.88f};  // the sky at the horizon
  float fogStart = 500.0f, fogEnd = 1500.0f; // metres
};

}  // namespace sky
