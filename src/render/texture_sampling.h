// How the textures here are sampled: linear filtering, clamped to the edge texels (tables whose
// first and last texels are their ends, pictures with no wrap), one level (no mipmaps). On the
// texture bound to `target`; the third axis's wrap is ignored where a target has none.
#pragma once

#include "render/gl.h"

namespace sky {

inline void sampleLinearClamped(GLenum target) {
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
}

}  // namespace sky
