#include "core/terrain/tile_texels.h"

#include <algorithm>
#include <cmath>

namespace sky {

namespace {

// Heights in kHeightStep steps from kLowestHeight, 24 bits (clamped to their range).
std::uint32_t height24(float h) {
  const double q = std::clamp((static_cast<double>(h) - kLowestHeight) / kHeightStep, 0.0, 16777215.0);  // exact in double
  return static_cast<std::uint32_t>(std::lround(q));
}

float fromHeight24(std::uint32_t bits) { return static_cast<float>(bits & 0xffffffu) * kHeightStep + kLowestHeight; }

std::uint32_t snorm(float v, float scale, std::uint32_t mask) {
  const long q = std::lround(std::clamp(v, -1.0f, 1.0f) * scale);
  return static_cast<std::uint32_t>(q) & mask;
}

float fromSnorm16(std::uint32_t bits) {
  const auto s = static_cast<std::int16_t>(static_cast<std::uint16_t>(bits & 0xffffu));
  return std::max(static_cast<float>(s) / 32767.0f, -1.0f);
}

float fromSnorm8(std::uint32_t bits) {
  const auto s = static_cast<std::int8_t>(static_cast<std::uint8_t>(bits & 0xffu));
  return std::max(static_cast<float>(s) / 127.0f, -1.0f);
}

glm::vec3 upNormal(float nx, float nz) { return {nx, std::sqrt(std::max(1.0f - nx * nx - nz * nz, 0.0f)), nz}; }

}  // namespace

void packTileTexels(const TileMesh& mesh, std::vector<TileTexel>& out) {
  out.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const TerrainVertex& v = mesh.vertices[i];
    out[i] = {height24(v.py) | (snorm(v.coarseNx, 127.0f, 0xffu) << 24),
              snorm(v.nx, 32767.0f, 0xffffu) | (snorm(v.nz, 32767.0f, 0xffffu) << 16),
              static_cast<std::uint32_t>(v.r) | (static_cast<std::uint32_t>(v.g) << 8) |
                  (static_cast<std::uint32_t>(v.b) << 16) | (static_cast<std::uint32_t>(v.a) << 24),
              height24(v.coarseHeight) | (snorm(v.coarseNz, 127.0f, 0xffu) << 24)};
  }
}

TileSample unpackTileTexel(const TileTexel& t) {
  TileSample s;
  s.height = fromHeight24(t.height);
  s.normal = upNormal(fromSnorm16(t.normalXZ), fromSnorm16(t.normalXZ >> 16));
  s.colour = glm::vec4(static_cast<float>(t.colour & 0xffu), static_cast<float>((t.colour >> 8) & 0xffu),
                       static_cast<float>((t.colour >> 16) & 0xffu), static_cast<float>(t.colour >> 24)) / 255.0f;
  s.coarseHeight = fromHeight24(t.coarseHeight);
  s.coarseNormal = upNormal(fromSnorm8(t.height >> 24), fromSnorm8(t.coarseHeight >> 24));
  return s;
}

}  // namespace sky
