// What the shaders need to light and fog the scene; derived from the time of day by the app.
#pragma once

#include <glm/vec3.hpp>

#include "core/sky/atmosphere.h"  // the display mapping's exposure
#include "core/sky/shadow_cascades.h"
#include "render/gl.h"  // GLuint
#include "render/shader_program.h"

namespace sky {

struct Lighting {
  // The light the land is lit by: the sun, or at night the moon (core/sky/night.h's keyLight).
  glm::vec3 sunDirection{0.4f, 0.6f, 0.2f};  // unit vector towards the sun
  glm::vec3 sunColour{1.0f, 0.97f, 0.9f};
  glm::vec3 ambient{0.28f, 0.32f, 0.38f};    // faint blue-grey sky light
  glm::vec3 fogColour{0.62f, 0.74f, 0.88f};  // the sky at the horizon (and the clear colour)
  float fogStart = 500.0f, fogEnd = 1500.0f; // metres
  // The sky cube map (SkyRenderer::texture()). Fog takes the sky's colour behind each
  // fragment: fogColour at the horizon, the haze below it, so a fully fogged terrain edge
  // seen from high up vanishes into the sky as well.
  GLuint skyTexture = 0;
  // --air scattering: the aerial perspective (render/aerial_textures.h) instead of the fog; the
  // terrain blends into the sky behind it from fogStart to fogEnd (the view's edge band).
  bool scattering = false;
  GLuint aerialInscatter = 0, aerialTransmittance = 0;
  float aerialReach = 1.0f;  // metres: the distance of the tables' last slice
  // The display mapping's exposure (scattering), with the eye's adaptation to the dark in it.
  float airExposure = static_cast<float>(kAirExposure);
  // The sun's shadows (render/shadow_maps.h): the maps' depth texture array, and this frame's
  // cascades (none: every surface is lit).
  GLuint shadowTexture = 0;
  ShadowSetup shadows;
  // The plane's landing light (after sunset): its position relative to the camera and its unit
  // direction; off when `landingLight` is false.
  bool landingLight = false;
  glm::vec3 lampPosition{0.0f}, lampDirection{1.0f, 0.0f, 0.0f};
};
// The most cascades the shaders take (shaders/lit_surface.glsl).
inline constexpr int kMaxShadowCascades = 4;

// Sets the uniforms of shaders/lit_surface.glsl (uSun*, uAmbient, uFog*, uSky on unit 0, the
// aerial perspective on units 2 and 3, the shadow maps on unit 4, uLogDepth for `farPlane`
// metres) on the program in use.
void setLightingUniforms(const ShaderProgram& program, const Lighting& light, float farPlane);

}  // namespace sky
