// The sun's shadow maps on the GPU (core/sky/shadow_cascades.h): one layer of a depth texture
// array per cascade, compared in hardware (sampler2DArrayShadow, linear: a 2 x 2 filtered
// comparison per lookup), and the framebuffer the shadow pass draws each layer through. With
// shadows off a 1 x 1 layer cleared to the farthest depth stays bound: a shadow sampler must
// always see a depth texture with comparison on (WebGL2 fails the draw otherwise).
#pragma once

#include "render/gl.h"

namespace sky {

class ShadowMaps {
 public:
  ShadowMaps() = default;
  ~ShadowMaps() { release(); }
  ShadowMaps(const ShadowMaps&) = delete;
  ShadowMaps& operator=(const ShadowMaps&) = delete;

  void release();  // deletes the texture and framebuffer (a no-op on a lost context)
  // Makes `layers` maps of `resolution`^2 (again after a lost context, or for a new quality);
  // 0 layers: the 1 x 1 stand-in. Keeps what it has when nothing changes.
  void ensure(int layers, int resolution);
  // Binds layer `layer` as the depth target, cleared, with the shadow pass's state (front faces
  // culled: the light sees the surfaces' backs, so lit faces never shade themselves; a slope-
  // scaled depth offset). end() restores the default framebuffer and state.
  void begin(int layer);
  void end();
  GLuint texture() const { return texture_; }
  int layers() const { return layers_; }
  int resolution() const { return resolution_; }

 private:
  GLuint texture_ = 0, framebuffer_ = 0;
  int layers_ = -1, resolution_ = 0;
};

}  // namespace sky
