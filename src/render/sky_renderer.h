// Draws the sky: a cube map baked on the CPU (core/sky/sky_cubemap.h, air_tables.h), looked up along each
// pixel's view ray by one screen-covering triangle, after everything else, at the far plane. Keeps the baked faces so a lost GL context
// can be rebuilt without baking again.
#pragma once

#include <string>

#include "core/math/camera.h"
#include "core/sky/sky_cubemap.h"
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
  // Last in the frame (before the HUD): fills the pixels nothing else covered.
  void draw(const Camera& camera);
  GLuint texture() const { return texture_; }  // the cube map, for the fog (render/lighting.h)

 private:
  void upload();

  ShaderProgram program_;
  GLuint vao_ = 0, vbo_ = 0, texture_ = 0;
  SkyCubemap cubemap_;
};

}  // namespace sky
