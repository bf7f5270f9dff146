#include "render/shadow_maps.h"

#include <algorithm>

#include "render/texture_sampling.h"

namespace sky {

void ShadowMaps::release() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_) glDeleteTextures(1, &texture_);
  framebuffer_ = texture_ = 0;
  layers_ = -1;
  resolution_ = 0;
}

void ShadowMaps::ensure(int layers, int resolution) {
  const int wantLayers = std::max(layers, 1), wantSize = layers > 0 ? resolution : 1;
  if (texture_ && layers_ == layers && resolution_ == wantSize) return;
  release();
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT24, wantSize, wantSize, wantLayers, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  sampleLinearClamped(GL_TEXTURE_2D_ARRAY);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  glGenFramebuffers(1, &framebuffer_);
  layers_ = layers;
  resolution_ = wantSize;
  if (layers == 0) {  // the stand-in: farthest depth, so every lookup is lit
    begin(0);
    end();
  }
}

void ShadowMaps::begin(int layer) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_, 0, layer);
  const GLenum none = GL_NONE;
  glDrawBuffers(1, &none);
  glReadBuffer(GL_NONE);
  glViewport(0, 0, resolution_, resolution_);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClearDepthf(1.0f);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 2.0f);
}

void ShadowMaps::end() {
  glDisable(GL_POLYGON_OFFSET_FILL);
  glCullFace(GL_BACK);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace sky
