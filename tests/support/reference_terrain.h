// The terrain generator exactly as the original design describes it, kept as the yardstick
// for tests and the benchmark: scalar Perlin noise per point, FBM summed per point, normals
// by central differences with four extra height queries per vertex (report section 4.3).
// Templated on the scalar so tests can evaluate it in extended precision.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/math/noise.h"
#include "core/terrain/terrain.h"

namespace sky::reference {

template <typename T>
T perlin(std::uint32_t seed, T x, T z) {
  static constexpr int kGradX[8] = {1, -1, 1, -1, 1, -1, 0, 0};
  static constexpr int kGradZ[8] = {1, 1, -1, -1, 0, 0, 1, -1};
  const T fx = std::floor(x), fz = std::floor(z);
  const auto ix = static_cast<std::int64_t>(fx), iz = static_cast<std::int64_t>(fz);
  const T tx = x - fx, tz = z - fz;
  const auto corner = [&](std::int64_t cx, std::int64_t cz, T ox, T oz) {
    const std::uint32_t g = latticeHash(seed, cx, cz) & 7u;
    return static_cast<T>(kGradX[g]) * ox + static_cast<T>(kGradZ[g]) * oz;
  };
  const auto fadeT = [](T t) { return t * t * t * (t * (t * T(6) - T(15)) + T(10)); };
  const T u = fadeT(tx), v = fadeT(tz);
  const T n00 = corner(ix, iz, tx, tz), n10 = corner(ix + 1, iz, tx - T(1), tz);
  const T n01 = corner(ix, iz + 1, tx, tz - T(1)), n11 = corner(ix + 1, iz + 1, tx - T(1), tz - T(1));
  const T a = n00 + (n10 - n00) * u;
  const T b = n01 + (n11 - n01) * u;
  return a + (b - a) * v;
}

template <typename T>
T height(std::uint32_t worldSeed, const FbmParams& p, T x, T z) {
  T sum = static_cast<T>(p.offset);
  for (int i = 0; i < p.octaves; ++i) {
    const T f = static_cast<T>(p.frequency) * std::pow(static_cast<T>(p.lacunarity), static_cast<T>(i));
    const T a = static_cast<T>(p.amplitude) * std::pow(static_cast<T>(p.persistence), static_cast<T>(i));
    sum += a * perlin<T>(octaveSeed(worldSeed, i), f * x, f * z);
  }
  return sum;
}

// Builds a tile the original way (heights, 4 extra queries per vertex for the normal, colour).
void buildTile(const Terrain& terrain, const TileKey& key, TileMesh& out);

}  // namespace sky::reference
