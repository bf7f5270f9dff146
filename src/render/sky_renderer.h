// Draws the sky: a cube map baked on the CPU (core/sky/sky_cubemap.h, air_tables.h), looked up along each
// pixel's view ray by one screen-covering triangle, after everything else, at the far plane. Keeps the baked faces so a lost GL context
// can be rebuilt without baking again.
#pragma once

#include <string>

#include "core/math/camera.h"
#include "core/sky/sky_cubemap.h"
#include "core/sky/night.h"
#include "core/sky/sky_model.h"
#include "render/gl.h"
#include "render/shader_program.h"

namespace sky {

class SkyRenderer {
 public:
  SkyRenderer() = default;
  ~SkyRenderer();
  SkyRenderer(const SkyRenderer&) = delete;
  SkyRenderer& operator=(const SkyRenderer&) = delete;

  // Deletes every GL object it holds; run when the context is lost (the calls are then
  // ignored), so a restored context starts from nothing. init() starts with it.
  void release();
  // Creates the GL objects (again after a lost context) and uploads the last baked sky.
  bool init(const std::string& shaderDir, std::string& error);
  // Bakes the gradient sky for a time of day (a few ms) and uploads it (--air fog).
  void setSky(const SkyState& sky);
  // Uploads a sky baked elsewhere (--air scattering: core/sky/air_tables.h).
  void setCubemap(SkyCubemap cubemap);
  // The moon and the stars' frame (core/sky/night.h), and the sun's direction (the moon's phase).
  void setNight(const Moon& moon, const glm::mat3& worldToStars) {
    moon_ = moon;
    worldToStars_ = worldToStars;
  }
  void setSun(const glm::vec3& sunDirection) { sunDirection_ = sunDirection; }
  // Last in the frame (before the HUD): fills the pixels nothing else covered; the stars and the
  // moon over the baked sky. `heightPixels`: the framebuffer's (a star is a pixel or two).
  void draw(const Camera& camera, int heightPixels);
  GLuint texture() const { return texture_; }  // the cube map, for the fog (render/lighting.h)

 private:
  void upload();

  ShaderProgram program_;
  GLuint vao_ = 0, vbo_ = 0, texture_ = 0;
  SkyCubemap cubemap_;
  Moon moon_;
  glm::mat3 worldToStars_{1.0f};
  glm::vec3 sunDirection_{0.0f, 1.0f, 0.0f};
};

}  // namespace sky
