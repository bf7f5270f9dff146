#include "core/terrain/tile_texels.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sky {

namespace {

std::uint32_t floatBits(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

float bitsFloat(std::uint32_t u) {
  float v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

std::uint32_t snorm16(float v) {
  const long q = std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f);
  return static_cast<std::uint32_t>(q) & 0xffffu;
}

float fromSnorm16(std::uint32_t bits) {
  const auto s = static_cast<std::int16_t>(static_cast<std::uint16_t>(bits & 0xffffu));
  return std::max(static_cast<float>(s) / 32767.0f, -1.0f);
}

}  // namespace

void packTileTexels(const TileMesh& mesh, std::vector<TileTexel>& out) {
  out.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const TerrainVertex& v = mesh.vertices[i];
    out[i] = {floatBits(v.py), snorm16(v.nx) | (snorm16(v.nz) << 16),
              static_cast<std::uint32_t>(v.r) | (static_cast<std::uint32_t>(v.g) << 8) |
                  (static_cast<std::uint32_t>(v.b) << 16) | (static_cast<std::uint32_t>(v.a) << 24),
              floatBits(v.coarseHeight)};
  }
}

TileSample unpackTileTexel(const TileTexel& t) {
  TileSample s;
  s.height = bitsFloat(t.height);
  const float nx = fromSnorm16(t.normalXZ), nz = fromSnorm16(t.normalXZ >> 16);
  s.normal = {nx, std::sqrt(std::max(1.0f - nx * nx - nz * nz, 0.0f)), nz};
  s.colour = glm::vec4(static_cast<float>(t.colour & 0xffu), static_cast<float>((t.colour >> 8) & 0xffu),
                       static_cast<float>((t.colour >> 16) & 0xffu), static_cast<float>(t.colour >> 24)) / 255.0f;
  s.coarseHeight = bitsFloat(t.coarseHeight);
  return s;
}

}  // namespace sky
