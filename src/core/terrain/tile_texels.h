// A tile's vertices as the GPU keeps them: one RGBA32UI texel per vertex in a layer of a
// texture array (render/terrain_renderer.h), which shaders/terrain.vert reads with texelFetch,
// so every patch is drawn from one shared grid mesh, many patches to a draw call.
//   x  the height: its low 24 bits count kHeightStep steps up from kLowestHeight (within 1 mm of
//      TerrainVertex::py from -16 to +16 km; the same height always gives the same bits, so tiles
//      that share a vertex still meet exactly); its high byte is the coarse normal's x
//   y  the normal's x (low 16 bits) and z (high 16 bits) as signed 16-bit fractions; its y is
//      sqrt(1 - x^2 - z^2), terrain normals pointing up
//   z  the land colour, RGB8 (r in the low byte; the beach is drawn over it per fragment), and
//      in the high byte the moisture 0..1 (continents; 255 for classic)
//   w  the coarse height (24 bits as in x) and, in its high byte, the coarse normal's z: what the
//      next coarser level has at this point, towards which the level-of-detail morph blends
//      (TerrainVertex::coarseHeight, coarseNx, coarseNz; the normal as signed 8-bit fractions)
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/terrain/terrain.h"

namespace sky {

inline constexpr float kLowestHeight = -16384.0f, kHeightStep = 1.0f / 512.0f;  // metres

struct TileTexel {
  std::uint32_t height, normalXZ, colour, coarseHeight;
};
static_assert(sizeof(TileTexel) == 16, "TileTexel is uploaded as is");

// Row-major like the vertices: (cells + 1)^2 texels.
void packTileTexels(const TileMesh& mesh, std::vector<TileTexel>& out);

// What the vertex shader reads back from a texel (the same arithmetic), for the tests.
struct TileSample {
  float height;
  glm::vec3 normal;
  glm::vec4 colour;  // 0..1
  float coarseHeight;
  glm::vec3 coarseNormal;
};
TileSample unpackTileTexel(const TileTexel& t);

}  // namespace sky
