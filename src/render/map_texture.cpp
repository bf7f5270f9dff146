#include "render/map_texture.h"

#include "render/texture_sampling.h"

namespace sky {

GLuint MapTexture::of(const WorldMap& map) {
  if (!map.hasPicture()) return 0;
  if (texture_ != 0 && revision_ == map.revision()) return texture_;
  if (texture_ == 0) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    sampleLinearClamped(GL_TEXTURE_2D);
  } else {
    glBindTexture(GL_TEXTURE_2D, texture_);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kMapPixels, kMapPixels, 0, GL_RGBA, GL_UNSIGNED_BYTE, map.rgba().data());
  glBindTexture(GL_TEXTURE_2D, 0);
  revision_ = map.revision();
  return texture_;
}

void MapTexture::release() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  texture_ = 0;
  revision_ = 0;
}

}  // namespace sky
