// The benchmark's yardstick is the design's algorithm: a seeded permutation table, classic
// Perlin noise in float, FBM, central-difference normals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/design_terrain.h"

namespace sky::design {
namespace {

TEST(DesignTerrain, TheTableIsASeededPermutationRepeatedOnce) {
  const PerlinNoise a(1), b(2);
  std::array<int, 256> sorted{};
  std::copy(a.table().begin(), a.table().begin() + 256, sorted.begin());
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 256; ++i) ASSERT_EQ(sorted[static_cast<std::size_t>(i)], i);
  for (int i = 0; i < 256; ++i) ASSERT_EQ(a.table()[static_cast<std::size_t>(i)], a.table()[static_cast<std::size_t>(i + 256)]);
  EXPECT_FALSE(std::equal(a.table().begin(), a.table().end(), b.table().begin())) << "the seed does not shuffle";
}

TEST(DesignTerrain, PerlinNoiseIsZeroOnTheLatticeSmoothAndBounded) {
  const PerlinNoise p(7);
  EXPECT_EQ(p.noise(3.0f, -5.0f), 0.0f);
  float lo = 1e9f, hi = -1e9f;
  for (int i = 0; i < 20000; ++i) {
    const float v = p.noise(static_cast<float>(i) * 0.1373f, static_cast<float>(i) * 0.0917f - 400.0f);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_GE(lo, -1.0f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_LT(lo, -0.4f);
  EXPECT_GT(hi, 0.4f);
  EXPECT_NEAR(p.noise(2.0f - 1e-4f, 0.37f), p.noise(2.0f + 1e-4f, 0.37f), 1e-3f);
}

TEST(DesignTerrain, ChunkNormalsAreTheCentralDifferences) {
  const DesignTerrain t(3);
  TileMesh mesh;
  t.buildChunk({0, 1, -2}, mesh);
  const std::size_t n = static_cast<std::size_t>(TerrainParams{}.cellsPerTile) + 1;
  ASSERT_EQ(mesh.vertices.size(), n * n);
  const TerrainVertex& v = mesh.vertices[n * 10 + 20];
  const float x = static_cast<float>(mesh.origin.x) + v.px, z = static_cast<float>(mesh.origin.z) + v.pz;
  EXPECT_EQ(v.py, t.height(x, z));
  // N = normalize(V2 x V1) = normalize(-(hR - hL), 2, -(hU - hD)) (up to scale).
  const float dx = t.height(x + 1, z) - t.height(x - 1, z), dz = t.height(x, z + 1) - t.height(x, z - 1);
  const float len = std::sqrt(dx * dx + 4.0f + dz * dz);
  EXPECT_NEAR(v.nx, -dx / len, 1e-5f);
  EXPECT_NEAR(v.ny, 2.0f / len, 1e-5f);
  EXPECT_NEAR(v.nz, -dz / len, 1e-5f);
}

}  // namespace
}  // namespace sky::design
