#include "support/reference_terrain.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "core/terrain/terrain_colour.h"

namespace sky::reference {

void buildTile(const Terrain& terrain, const TileKey& key, TileMesh& out) {
  const TerrainParams& p = terrain.params();
  const FbmParams& fbm = p.fbm;
  const std::uint32_t seed = terrain.seed();
  const int n = p.cellsPerTile + 1;
  const double step = p.cellSize * std::ldexp(1.0, key.level);
  out.key = key;
  out.origin = tileOrigin(p, key);
  out.vertices.resize(static_cast<std::size_t>(n) * n);
  const auto h = [&](double x, double z) { return height<double>(seed, fbm, x, z); };
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double x = out.origin.x + c * step, z = out.origin.z + r * step;
      const double y = h(x, z);
      // Central differences one metre either side: V1 = (2, hR - hL, 0), V2 = (0, hU - hD, 2).
      const double hl = h(x - 1.0, z), hr = h(x + 1.0, z), hd = h(x, z - 1.0), hu = h(x, z + 1.0);
      const glm::dvec3 v1(2.0, hr - hl, 0.0), v2(0.0, hu - hd, 2.0);
      const glm::vec3 nrm(glm::normalize(glm::cross(v2, v1)));
      const glm::vec3 col = terrainColour(static_cast<float>(y), 1.0f - nrm.y);
      const auto byte = [](float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
      out.vertices[static_cast<std::size_t>(r) * n + c] = {
          static_cast<float>(c * step), static_cast<float>(y), static_cast<float>(r * step),
          nrm.x, nrm.y, nrm.z, byte(col.r), byte(col.g), byte(col.b), 255, static_cast<float>(y)};
    }
  }
}

}  // namespace sky::reference
