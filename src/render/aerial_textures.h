// The aerial perspective's tables on the GPU (--air scattering): the in-scattered light as a
// 3D texture (azimuth from the sun x elevation x distance) and the transmittance as a 2D one
// (elevation x distance), RGBA16F and filtered, read by shaders/lit_surface.glsl. Keeps the
// last tables so a lost GL context is rebuilt without baking again.
#pragma once

#include <vector>

#include "core/sky/air_tables.h"
#include "render/gl.h"

namespace sky {

class AerialTextures {
 public:
  AerialTextures() = default;
  ~AerialTextures();
  AerialTextures(const AerialTextures&) = delete;
  AerialTextures& operator=(const AerialTextures&) = delete;

  void release();  // deletes the textures (a no-op on a lost context)
  void init();     // makes the textures (again after a lost context) and uploads the last tables
  void set(const AirTables& tables);  // uploads new tables
  GLuint inscatter() const { return inscatter_; }
  GLuint transmittance() const { return transmittance_; }

 private:
  void upload();

  GLuint inscatter_ = 0, transmittance_ = 0;
  std::vector<float> inscatterTexels_, transmittanceTexels_;
};

}  // namespace sky
