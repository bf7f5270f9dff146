// The texels a tile lives in on the GPU (core/terrain/tile_texels.h): read back as the vertex
// shader reads them, they give the mesh's heights and coarse heights to 1 mm (equal heights as
// equal values), its colours exactly, its normals to 16-bit and the coarse normals to 8-bit
// precision.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/terrain/tile_texels.h"

namespace sky {
namespace {

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(TileTexels, ReadBackAsTheShaderDoesGivesTheMesh) {
  TerrainParams continents;
  continents.preset = TerrainPreset::Continents;
  const Terrain classicWorld(7), continentsWorld(7, continents);
  TileMesh mesh;
  TileScratch scratch;
  for (const TileKey& key : {TileKey{0, -2, 3}, TileKey{4, 1, -1}, TileKey{2, 30, -40}}) {
    const Terrain& terrain = key.level == 4 ? classicWorld : continentsWorld;
    terrain.buildTile(key, mesh, scratch);
    std::vector<TileTexel> texels;
    packTileTexels(mesh, texels);
    ASSERT_EQ(texels.size(), mesh.vertices.size());
    double worstNormal = 0.0, worstCoarseNormal = 0.0;
    for (std::size_t i = 0; i < texels.size(); ++i) {
      const TerrainVertex& v = mesh.vertices[i];
      const TileSample s = unpackTileTexel(texels[i]);
      ASSERT_NEAR(s.height, v.py, 0.5f * kHeightStep) << "vertex " << i;
      ASSERT_NEAR(s.coarseHeight, v.coarseHeight, 0.5f * kHeightStep) << "vertex " << i;
      if (v.coarseHeight == v.py) {
        ASSERT_TRUE(sameBits(s.coarseHeight, s.height)) << "one height, one texel value: vertex " << i;
      }
      ASSERT_EQ(s.colour.r * 255.0f, static_cast<float>(v.r));
      ASSERT_EQ(s.colour.g * 255.0f, static_cast<float>(v.g));
      ASSERT_EQ(s.colour.b * 255.0f, static_cast<float>(v.b));
      ASSERT_EQ(s.colour.a * 255.0f, static_cast<float>(v.a));  // the moisture (continents)
      worstNormal = std::max({worstNormal, std::fabs(double(s.normal.x - v.nx)), std::fabs(double(s.normal.y - v.ny)),
                              std::fabs(double(s.normal.z - v.nz))});
      worstCoarseNormal = std::max({worstCoarseNormal, std::fabs(double(s.coarseNormal.x - v.coarseNx)),
                                    std::fabs(double(s.coarseNormal.z - v.coarseNz))});
    }
    EXPECT_LT(worstNormal, 2e-4) << "level " << key.level;
    EXPECT_LT(worstCoarseNormal, 0.5 / 127.0 + 1e-6) << "level " << key.level;
  }
}

TEST(TileTexels, ExtremeNormalsKeepTheirSign) {
  TileMesh mesh;
  mesh.vertices = {{0, -12.5f, 0, -1.0f, 0.0f, 0.0f, 1, 2, 3, 255, -3.0f, -1.0f, 0.0f},
                   {0, 900.0f, 0, 0.6f, 0.0f, -0.8f, 0, 0, 0, 255, 1.0f, 0.0f, -0.6f}};
  std::vector<TileTexel> texels;
  packTileTexels(mesh, texels);
  const TileSample a = unpackTileTexel(texels[0]), b = unpackTileTexel(texels[1]);
  EXPECT_FLOAT_EQ(a.normal.x, -1.0f);
  EXPECT_FLOAT_EQ(a.normal.z, 0.0f);
  EXPECT_NEAR(b.normal.x, 0.6f, 1e-4);
  EXPECT_NEAR(b.normal.z, -0.8f, 1e-4);
  EXPECT_NEAR(b.normal.y, 0.0f, 1e-2);
  EXPECT_FLOAT_EQ(a.height, -12.5f);
  EXPECT_FLOAT_EQ(b.coarseHeight, 1.0f);
  EXPECT_FLOAT_EQ(a.coarseNormal.x, -1.0f);
  EXPECT_NEAR(b.coarseNormal.z, -0.6f, 0.5f / 127.0f);
  EXPECT_NEAR(b.coarseNormal.y, 0.8f, 0.01f);
}

}  // namespace
}  // namespace sky
