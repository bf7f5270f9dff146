#include "render/lighting.h"

#include <algorithm>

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
  // The aerial perspective's samplers always point at their own units: a sampler3D and the
  // samplerCube on one unit would make every draw fail, fog or not.
  program.set("uScattering", light.scattering ? 1 : 0);
  program.set("uAerialInscatter", 2);
  program.set("uAerialTransmittance", 3);
  program.set("uAerialReach", light.aerialReach);
  program.set("uAirExposure", light.airExposure);
  program.set("uAirGamma", static_cast<float>(kAirGamma));
  program.set("uLampPosition", glm::vec4(light.lampPosition, light.landingLight ? 1.0f : 0.0f));
  program.set("uLampDirection", light.lampDirection);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_3D, light.aerialInscatter);
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_2D, light.aerialTransmittance);

  const ShadowSetup& shadows = light.shadows;
  const int cascades = std::min(static_cast<int>(shadows.cascades.size()), kMaxShadowCascades);
  program.set("uShadowMap", 4);
  program.set("uShadowCascades", cascades);
  program.set("uShadowTaps", shadows.taps);
  program.set("uShadowResolution", static_cast<float>(std::max(shadows.resolution, 1)));
  program.set("uShadowStrength", shadows.strength);
  static constexpr const char* kMatrix[kMaxShadowCascades] = {"uShadowMatrix[0]", "uShadowMatrix[1]",
                                                               "uShadowMatrix[2]", "uShadowMatrix[3]"};
  static constexpr const char* kSphere[kMaxShadowCascades] = {"uShadowSphere[0]", "uShadowSphere[1]",
                                                               "uShadowSphere[2]", "uShadowSphere[3]"};
  glm::vec4 texels(0.0f);
  for (int i = 0; i < cascades; ++i) {
    const ShadowCascade& c = shadows.cascades[static_cast<std::size_t>(i)];
    program.set(kMatrix[i], c.lightViewProjection);
    program.set(kSphere[i], glm::vec4(c.centre, c.radius));
    texels[i] = c.texelMetres;
  }
  program.set("uShadowTexel", texels);
  glActiveTexture(GL_TEXTURE4);
  glBindTexture(GL_TEXTURE_2D_ARRAY, light.shadowTexture);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace sky
