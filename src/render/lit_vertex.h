// The vertex layout of a lit mesh (core's AircraftVertex): location 0 position, 1 normal
// (floats), 2 colour (RGBA8, normalised). The terrain keeps its vertices in textures instead
// (terrain_renderer.h).
#pragma once

#include <cstddef>

#include "render/gl.h"

namespace sky {

// For the vertex buffer bound to GL_ARRAY_BUFFER, into the bound vertex array.
template <typename Vertex>
void setLitVertexAttributes() {
  const GLsizei stride = sizeof(Vertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, px)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, nx)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(Vertex, r)));
}

}  // namespace sky
