#include "render/lighting.h"

#include "core/math/depth.h"

namespace sky {

void setLightingUniforms(const ShaderProgram& program, const Lighting& light, float farPlane) {
  program.set("uLogDepth", static_cast<float>(logDepthScale(farPlane)));
  program.set("uSunDirection", light.sunDirection);
  program.set("uSunColour", light.sunColour);
  program.set("uAmbient", light.ambient);
  program.set("uSky", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_CUBE_MAP, light.skyTexture);
  program.set("uFogStart", light.fogStart);
  program.set("uFogEnd", light.fogEnd);
}

}  // namespace sky
