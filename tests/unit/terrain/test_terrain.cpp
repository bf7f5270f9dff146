// Terrain meshes: the one height function, seamless tiles, precision far from the origin,
// agreement with the original design's generator, coarse levels' golden hash, colour bands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "core/terrain/terrain.h"
#include "core/terrain/terrain_colour.h"
#include "support/mesh_surface.h"
#include "support/reference_terrain.h"

namespace sky {
namespace {

TileMesh build(const Terrain& t, const TileKey& key) {
  TileMesh m;
  TileScratch s;
  t.buildTile(key, m, s);
  return m;
}

TEST(TileMesh, VertexHeightsAreHeightAtBitForBit) {
  const Terrain terrain(42);
  const TileKey key{0, -3, 5};
  const TileMesh m = build(terrain, key);
  const int n = terrain.params().cellsPerTile + 1;
  ASSERT_EQ(m.vertices.size(), static_cast<std::size_t>(n * n));
  const double step = terrain.params().cellSize;
  for (int r = 0; r < n; r += 7) {
    for (int c = 0; c < n; c += 5) {
      const TerrainVertex& v = m.vertices[static_cast<std::size_t>(r * n + c)];
      const double x = m.origin.x + c * step, z = m.origin.z + r * step;
      EXPECT_EQ(v.py, static_cast<float>(terrain.heightAt(x, z)));
      const glm::vec3 nrm = terrain.normalAt(x, z);
      EXPECT_EQ(v.nx, nrm.x);
      EXPECT_EQ(v.nz, nrm.z);
    }
  }
}

TEST(TileMesh, CoarseHeightIsTheParentMeshAtEachVertex) {
  const Terrain terrain(11);
  const TerrainParams& p = terrain.params();
  const int n = p.cellsPerTile + 1;
  for (const TileKey& child : {TileKey{0, -3, 5}, TileKey{0, 4, -7}, TileKey{2, 1, 1}}) {
    const TileMesh m = build(terrain, child);
    const TileKey parentKey = tileAt(p, m.origin.x + 1.0, m.origin.z + 1.0, child.level + 1);
    const TileMesh parent = build(terrain, parentKey);
    const double step = tileSize(p, child.level) / p.cellsPerTile;
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        const TerrainVertex& v = m.vertices[static_cast<std::size_t>(r * n + c)];
        if (r % 2 == 0 && c % 2 == 0) {
          EXPECT_EQ(v.coarseHeight, v.py) << "a vertex the coarser grid shares";
        }
        const double x = m.origin.x + c * step, z = m.origin.z + r * step;
        ASSERT_NEAR(v.coarseHeight, meshSurface(parent, p, x, z), 1e-3) << child.level << " " << c << "," << r;
      }
    }
  }
}

TEST(TileMesh, NeighbouringTilesShareEdgePositionsAndNormals) {
  const Terrain terrain(7);
  const int n = terrain.params().cellsPerTile + 1;
  const TileMesh a = build(terrain, {0, -1, -1});
  const TileMesh east = build(terrain, {0, 0, -1});
  const TileMesh south = build(terrain, {0, -1, 0});
  for (int i = 0; i < n; ++i) {
    // a's east edge (c = n-1) against east's west edge (c = 0), in world space.
    const TerrainVertex& va = a.vertices[static_cast<std::size_t>(i * n + n - 1)];
    const TerrainVertex& vb = east.vertices[static_cast<std::size_t>(i * n)];
    EXPECT_NEAR(a.origin.x + va.px, east.origin.x + vb.px, 1e-6);
    EXPECT_NEAR(a.origin.z + va.pz, east.origin.z + vb.pz, 1e-6);
    EXPECT_NEAR(va.py, vb.py, 1e-6);
    EXPECT_EQ(va.coarseHeight, vb.coarseHeight) << "the morph meets on the edge";
    EXPECT_NEAR(va.nx, vb.nx, 1e-6);
    EXPECT_NEAR(va.ny, vb.ny, 1e-6);
    EXPECT_NEAR(va.nz, vb.nz, 1e-6);
    // a's south edge (r = n-1) against south's north edge (r = 0).
    const TerrainVertex& vs = a.vertices[static_cast<std::size_t>((n - 1) * n + i)];
    const TerrainVertex& vn = south.vertices[static_cast<std::size_t>(i)];
    EXPECT_NEAR(a.origin.z + vs.pz, south.origin.z + vn.pz, 1e-6);
    EXPECT_NEAR(vs.py, vn.py, 1e-6);
    EXPECT_EQ(vs.coarseHeight, vn.coarseHeight);
    EXPECT_NEAR(vs.nx, vn.nx, 1e-6);
    EXPECT_NEAR(vs.nz, vn.nz, 1e-6);
  }
}

TEST(TileMesh, AgreesWithTheOriginalDesignsGenerator) {
  const Terrain terrain(3);
  for (const TileKey key : {TileKey{0, 0, 0}, TileKey{0, -17, 9}}) {
    const TileMesh fast = build(terrain, key);
    TileMesh ref;
    reference::buildTile(terrain, key, ref);
    ASSERT_EQ(fast.vertices.size(), ref.vertices.size());
    for (std::size_t i = 0; i < fast.vertices.size(); ++i) {
      EXPECT_NEAR(fast.vertices[i].py, ref.vertices[i].py, 1e-3) << i;
      EXPECT_NEAR(fast.vertices[i].nx, ref.vertices[i].nx, 1e-2) << i;
      EXPECT_NEAR(fast.vertices[i].ny, ref.vertices[i].ny, 1e-2) << i;
      EXPECT_NEAR(fast.vertices[i].nz, ref.vertices[i].nz, 1e-2) << i;
    }
  }
}

TEST(TileMesh, IndicesMakeTwoCounterClockwiseTrianglesPerCell) {
  const std::vector<std::uint16_t> idx = buildTileIndices(4);
  ASSERT_EQ(idx.size(), 4u * 4u * 6u);
  // The first triangle's winding seen from above (+y): cross of its edges points up.
  const auto pos = [](int i) { return glm::vec3(i % 5, 0.0f, i / 5); };
  const glm::vec3 a = pos(idx[0]), b = pos(idx[1]), c = pos(idx[2]);
  EXPECT_GT(glm::cross(b - a, c - a).y, 0.0f);
  for (std::uint16_t i : idx) EXPECT_LT(i, 25);
}

// FNV-1a over the bytes of `bits`, lowest first (the same on any byte order).
void mixBits(std::uint64_t& h, std::uint64_t bits, int bytes) {
  for (int i = 0; i < bytes; ++i) {
    h ^= (bits >> (8 * i)) & 0xffu;
    h *= 1099511628211ull;
  }
}

template <typename T>
std::uint64_t bitsOf(T v) {
  static_assert(sizeof(T) == 4 || sizeof(T) == 8, "float or double");
  std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t> bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

// The golden hash of heights at coarse levels (test_noise.cpp holds FBM's at scattered points):
// heightAt on a 65 x 65 grid of level-L vertex positions (spacing cellSize * 2^L: every multiple
// of it is a vertex of a level-L tile whatever cellsPerTile is, so the hash does not depend on the
// tile size), and the level-L tiles that hold those points, of 64 or of 32 cells, have exactly
// those heights there (as float) and normalAt's normals. Natively and in WebAssembly alike.
TEST(Determinism, CoarseLevelHeightsMatchTheGoldenHashOnEveryTarget) {
  struct Level {
    int level;
    std::uint64_t golden;  // computed once and committed; update it if the generator changes on purpose
  };
  for (const int cells : {64, 32}) {
    TerrainParams p;
    p.cellsPerTile = cells;
    const Terrain terrain(42, p);
    const int n = cells + 1;
    for (const Level& l : {Level{3, 0x4659e66e59587830ull}, Level{6, 0x67df88ac7a44f666ull}}) {
      const double step = p.cellSize * std::ldexp(1.0, l.level);
      std::unordered_map<TileKey, TileMesh, TileKeyHash> tiles;
      std::uint64_t h = 1469598103934665603ull;
      for (std::int64_t j = -17; j <= 47; ++j) {
        for (std::int64_t i = -40; i <= 24; ++i) {
          const double x = static_cast<double>(i) * step, z = static_cast<double>(j) * step;
          const double height = terrain.heightAt(x, z);
          mixBits(h, bitsOf(height), 8);
          // The level-L tile that holds the point has a vertex on it.
          const TileKey key = tileAt(p, x, z, l.level);
          auto tile = tiles.find(key);
          if (tile == tiles.end()) tile = tiles.emplace(key, build(terrain, key)).first;
          const TileMesh& m = tile->second;
          const double c = (x - m.origin.x) / step, r = (z - m.origin.z) / step;
          ASSERT_TRUE(c == std::floor(c) && r == std::floor(r) && c >= 0 && r >= 0 && c < n && r < n) << c << ", " << r;
          const TerrainVertex& v = m.vertices[static_cast<std::size_t>(r) * n + static_cast<std::size_t>(c)];
          ASSERT_EQ(bitsOf(v.py), bitsOf(static_cast<float>(height)))
              << cells << " cells, level " << l.level << " at " << x << ", " << z;
          const glm::vec3 nrm = terrain.normalAt(x, z);
          ASSERT_EQ(v.nx, nrm.x);
          ASSERT_EQ(v.ny, nrm.y);
          ASSERT_EQ(v.nz, nrm.z);
        }
      }
      EXPECT_GE(tiles.size(), 4u) << "the grid crosses tile edges both ways";
      EXPECT_EQ(h, l.golden) << cells << " cells, level " << l.level << std::hex << ": got 0x" << h;
    }
  }
}

TEST(FarOrigin, HeightsStaySmoothAndExact1e8MetresOut) {
  // Along a 20 m line at (1e8, 1e8): the double evaluation against extended precision, and
  // steps between 10 cm samples no larger than the slope allows (no quantisation).
  const Terrain terrain(42);
  const FbmParams& p = terrain.params().fbm;
  double worstError = 0.0, worstStep = 0.0;
  double previous = terrain.heightAt(1e8, 1e8);
  for (int i = 1; i <= 200; ++i) {
    const double x = 1e8 + i * 0.1, z = 1e8 + i * 0.05;
    const double h = terrain.heightAt(x, z);
    const long double exact = reference::height<long double>(42, p, static_cast<long double>(x), static_cast<long double>(z));
    worstError = std::max(worstError, std::fabs(h - static_cast<double>(exact)));
    worstStep = std::max(worstStep, std::fabs(h - previous));
    previous = h;
  }
  EXPECT_LT(worstError, 0.01);  // 1 cm
  EXPECT_LT(worstStep, 0.2);    // 10 cm apart: a slope of 2 at most, never a jump
  // And the mesh there is as smooth as near the origin (its vertices are local floats).
  const TileKey key = tileAt(terrain.params(), 1e8, 1e8);
  const TileMesh m = build(terrain, key);
  const int n = terrain.params().cellsPerTile + 1;
  for (int c = 0; c + 1 < n; ++c) {
    EXPECT_NEAR(m.vertices[static_cast<std::size_t>(c + 1)].px - m.vertices[static_cast<std::size_t>(c)].px,
                terrain.params().cellSize, 1e-4);
  }
}

TEST(Colours, BandsByHeightWithSmoothBlends) {
  using namespace colours;
  const auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 0.02f; };
  EXPECT_TRUE(near(terrainColour(-60.0f, 0.0f), kDeepWater));
  EXPECT_TRUE(near(terrainColour(1.0f, 0.0f), kSand));
  EXPECT_TRUE(near(terrainColour(15.0f, 0.0f), kGrass));
  EXPECT_TRUE(near(terrainColour(42.0f, 0.0f), kRock));
  EXPECT_TRUE(near(terrainColour(70.0f, 0.0f), kSnow));
  // Blends: halfway through 30-35 is between grass and rock; no jump anywhere.
  const glm::vec3 mid = terrainColour(32.5f, 0.0f);
  EXPECT_FALSE(near(mid, kGrass));
  EXPECT_FALSE(near(mid, kRock));
  for (float h = -10.0f; h < 80.0f; h += 0.05f) {
    EXPECT_LT(glm::length(terrainColour(h + 0.05f, 0.0f) - terrainColour(h, 0.0f)), 0.08f) << h;
  }
  // Steep grass slopes show rock.
  EXPECT_TRUE(near(terrainColour(15.0f, 0.6f), kRock));
}

// The vertices carry the land and terrain.frag draws the beach over it per fragment: together
// they are the design's table above the water line (sand 0-2 m, into grass by 3 m).
TEST(Colours, LandUnderABeachPerFragmentIsTheDesignsTable) {
  using namespace colours;
  const auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 0.02f; };
  EXPECT_TRUE(near(terrainLandColour(1.0f, 0.0f), kGrass)) << "under the sand: grass";
  EXPECT_TRUE(near(terrainLandColour(-5.0f, 0.0f), kGrass)) << "drowned vertices carry the land too";
  EXPECT_EQ(terrainBeach(1.0f, 0.0f), 1.0f);
  EXPECT_EQ(terrainBeach(3.5f, 0.0f), 0.0f);
  EXPECT_TRUE(near(terrainSand(1.0f), kSand));
  float worst = 0.0f;
  for (float h = 0.0f; h < 80.0f; h += 0.05f) {
    for (const float s : {0.0f, 0.2f, 0.35f, 0.6f}) {
      const glm::vec3 whole = glm::mix(terrainLandColour(h, s), terrainSand(h), terrainBeach(h, s));
      worst = std::max(worst, glm::length(whole - terrainColour(h, s)));
    }
  }
  EXPECT_LT(worst, 0.03f);
}

}  // namespace
}  // namespace sky
