// For the tests: the height of a tile's mesh at a world point, as the GPU draws it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/terrain/terrain.h"

namespace sky {

// The height of a tile's mesh at world (x, z) as buildTileIndices triangulates it: each cell
// split along the diagonal from (c + 1, r) to (c, r + 1).
inline double meshSurface(const TileMesh& m, const TerrainParams& p, double x, double z) {
  const int n = p.cellsPerTile + 1;
  const double step = tileSize(p, m.key.level) / p.cellsPerTile;
  const double fx = (x - m.origin.x) / step, fz = (z - m.origin.z) / step;
  const int c = std::min(static_cast<int>(std::floor(fx)), n - 2), r = std::min(static_cast<int>(std::floor(fz)), n - 2);
  const double u = fx - c, v = fz - r;
  const auto h = [&](int cc, int rr) { return static_cast<double>(m.vertices[static_cast<std::size_t>(rr * n + cc)].py); };
  if (u + v <= 1.0) return h(c, r) + u * (h(c + 1, r) - h(c, r)) + v * (h(c, r + 1) - h(c, r));
  return h(c + 1, r + 1) + (1.0 - u) * (h(c, r + 1) - h(c + 1, r + 1)) + (1.0 - v) * (h(c + 1, r) - h(c + 1, r + 1));
}

}  // namespace sky
