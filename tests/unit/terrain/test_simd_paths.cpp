// The tile kernels' paths (scalar, SSE2, AVX2 where the CPU has it natively; scalar and SIMD128 in
// WebAssembly) give the same bits: heights and gradients in double, and every vertex (height,
// normal, colour, coarse height), on tiles of several sizes and levels near the origin and 1e8 m
// out, for classic and for the continents; and the scalar path is the per-point height function
// and colour table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/terrain/classic_kernel.h"
#include "core/terrain/continents.h"
#include "core/terrain/terrain.h"
#include "core/terrain/terrain_colour.h"

namespace sky {
namespace {

const SimdPath kAllPaths[] = {SimdPath::Scalar, SimdPath::Sse2, SimdPath::Avx2, SimdPath::Simd128};

std::vector<SimdPath> simdPaths() {  // the available ones but scalar
  std::vector<SimdPath> paths;
  for (const SimdPath p : kAllPaths) {
    if (p != SimdPath::Scalar && simdPathAvailable(p)) paths.push_back(p);
  }
  return paths;
}

TEST(SimdPaths, TheTargetsPathsAreThere) {
  EXPECT_TRUE(simdPathAvailable(SimdPath::Scalar));
#if defined(__EMSCRIPTEN__)
  EXPECT_TRUE(simdPathAvailable(SimdPath::Simd128)) << "the WebAssembly build has SIMD128";
  EXPECT_FALSE(simdPathAvailable(SimdPath::Sse2));
  EXPECT_EQ(bestSimdPath(), SimdPath::Simd128);
#elif defined(__x86_64__)
  EXPECT_TRUE(simdPathAvailable(SimdPath::Sse2)) << "every x86-64 CPU has SSE2";
  EXPECT_FALSE(simdPathAvailable(SimdPath::Simd128));
  EXPECT_EQ(bestSimdPath(), __builtin_cpu_supports("avx2") ? SimdPath::Avx2 : SimdPath::Sse2);
  if (!simdPathAvailable(SimdPath::Avx2)) std::printf("note: this CPU has no AVX2; that path is not compared\n");
#else
  GTEST_SKIP() << "no SIMD path for this target: the scalar one alone";
#endif
  EXPECT_FALSE(simdPaths().empty()) << "no SIMD path to compare with the scalar one";
}

// Entries per row in TileScratch's value, ddx and ddz: the row padded to whole lanes.
std::size_t rowStride(int n) {
  const std::size_t lanes = classic_kernel::kColumnBlock;
  return (static_cast<std::size_t>(n) + lanes - 1) / lanes * lanes;
}

std::string where(const TileKey& k, int cells) {
  return std::to_string(cells) + " cells, level " + std::to_string(k.level) + " tile (" + std::to_string(k.x) + ", " +
         std::to_string(k.z) + ")";
}

// Tiles of every level from 0 to 7 around the origin, at both signs, and around (1e8, -1e8) m.
std::vector<TileKey> tilesToCompare(const TerrainParams& p) {
  std::vector<TileKey> keys;
  for (int level = 0; level < 8; ++level) {
    for (int i = 0; i < 6; ++i) keys.push_back({level, i * 5 - 13, 7 - i * 3});
  }
  for (const double far : {1e8, -1e8}) {
    for (int i = 0; i < 6; ++i) {
      const TileKey k = tileAt(p, far + i * 300.0, -far + i * 170.0, i % 3);
      keys.push_back(k);
    }
  }
  return keys;
}

TEST(SimdPaths, EveryPathBuildsTheScalarTileBitForBit) {
  for (const int cells : {32, 64, 38}) {  // 33, 65 and 39 vertices a row: never whole lanes
    TerrainParams p;
    p.cellsPerTile = cells;
    const Terrain terrain(42, p);
    const int n = cells + 1;
    const std::size_t stride = rowStride(n);
    for (const TileKey& key : tilesToCompare(p)) {
      TileMesh scalar;
      TileScratch scalarScratch;
      terrain.buildTile(key, scalar, scalarScratch, SimdPath::Scalar);
      for (const SimdPath path : simdPaths()) {
        TileMesh simd;
        TileScratch simdScratch;
        terrain.buildTile(key, simd, simdScratch, path);
        SCOPED_TRACE(std::string(simdPathName(path)) + ", " + where(key, cells));
        ASSERT_EQ(simd.vertices.size(), scalar.vertices.size());
        ASSERT_EQ(0, std::memcmp(simd.vertices.data(), scalar.vertices.data(), scalar.vertices.size() * sizeof(TerrainVertex)))
            << "the vertices differ";
        // Heights and gradients in double, every vertex of each row (not the rows' padding).
        ASSERT_EQ(simdScratch.value.size(), scalarScratch.value.size());
        for (int r = 0; r < n; ++r) {
          const std::size_t at = static_cast<std::size_t>(r) * stride, bytes = static_cast<std::size_t>(n) * sizeof(double);
          ASSERT_EQ(0, std::memcmp(&simdScratch.value[at], &scalarScratch.value[at], bytes)) << "heights differ in row " << r;
          ASSERT_EQ(0, std::memcmp(&simdScratch.ddx[at], &scalarScratch.ddx[at], bytes)) << "d/dx differs in row " << r;
          ASSERT_EQ(0, std::memcmp(&simdScratch.ddz[at], &scalarScratch.ddz[at], bytes)) << "d/dz differs in row " << r;
        }
        EXPECT_EQ(simd.minHeight, scalar.minHeight);
        EXPECT_EQ(simd.maxHeight, scalar.maxHeight);
      }
    }
  }
}

TerrainParams continentsParams(int cells) {
  TerrainParams p;
  p.preset = TerrainPreset::Continents;
  p.cellsPerTile = cells;
  return p;
}

// The continents: tiles of levels 0 to 7 spread over 1000 km (sea, coasts, plains and ranges),
// around (1e8, -1e8) m, and at 1e10 m, the farthest start, where the finest octaves' cells pass
// 2^31 and their lattice lookups leave the lanes.
std::vector<TileKey> continentsTilesToCompare(const TerrainParams& p) {
  std::vector<TileKey> keys;
  for (int level = 0; level < 8; ++level) {
    for (int i = 0; i < 6; ++i) {
      const double x = ((i * 977 + level * 131) % 1000 - 500) * 1000.0, z = ((i * 613 + level * 257) % 1000 - 500) * 1000.0;
      keys.push_back(tileAt(p, x, z, level));
    }
  }
  for (const double far : {1e8, -1e8}) {
    for (int i = 0; i < 6; ++i) keys.push_back(tileAt(p, far + i * 3000.0, -far + i * 1700.0, i % 4));
  }
  for (int i = 0; i < 3; ++i) keys.push_back(tileAt(p, 1e10 - i * 9000.0, (i - 1) * 1e10, i));
  return keys;
}

TEST(SimdPaths, EveryPathBuildsTheScalarContinentsTileBitForBit) {
  for (const int cells : {64, 38}) {
    for (const bool erosion : {false, true}) {
      TerrainParams p = continentsParams(cells);
      p.erosion = erosion;
      const Terrain terrain(42, p);
      int ranges = 0;  // tiles with mountains in them: their ridges are evaluated too
      for (const TileKey& key : continentsTilesToCompare(p)) {
        TileMesh scalar;
        TileScratch scalarScratch;
        terrain.buildTile(key, scalar, scalarScratch, SimdPath::Scalar);
        ranges += scalar.maxHeight > 1500.0f;
        for (const SimdPath path : simdPaths()) {
          TileMesh simd;
          TileScratch simdScratch;
          terrain.buildTile(key, simd, simdScratch, path);
          SCOPED_TRACE(std::string(simdPathName(path)) + (erosion ? ", eroded" : "") + " continents, " + where(key, cells));
          ASSERT_EQ(simd.vertices.size(), scalar.vertices.size());
          ASSERT_EQ(0, std::memcmp(simd.vertices.data(), scalar.vertices.data(), scalar.vertices.size() * sizeof(TerrainVertex)))
              << "the vertices differ";
          // Heights and gradients in double: the level's, the next level's and the colours'.
          const auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
            return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
          };
          EXPECT_TRUE(same(simdScratch.value, scalarScratch.value)) << "heights differ";
          EXPECT_TRUE(same(simdScratch.ddx, scalarScratch.ddx)) << "d/dx differs";
          EXPECT_TRUE(same(simdScratch.ddz, scalarScratch.ddz)) << "d/dz differs";
          EXPECT_TRUE(same(simdScratch.coarseDdx, scalarScratch.coarseDdx) &&
                      same(simdScratch.coarseDdz, scalarScratch.coarseDdz))
              << "the next level's gradients differ";
          EXPECT_TRUE(same(simdScratch.tintValue, scalarScratch.tintValue) && same(simdScratch.tintDdx, scalarScratch.tintDdx) &&
                      same(simdScratch.tintDdz, scalarScratch.tintDdz))
              << "the colours' heights differ";
          if (erosion) {
            EXPECT_TRUE(simdScratch.crease == scalarScratch.crease && simdScratch.sediment == scalarScratch.sediment)
                << "the erosion's colours differ";
          }
          EXPECT_EQ(simd.minHeight, scalar.minHeight);
          EXPECT_EQ(simd.maxHeight, scalar.maxHeight);
        }
      }
      EXPECT_GT(ranges, 0) << "no tile in a range: the ridges went untested";
    }
  }
}

// The scalar path's blocks are Continents::sample per point, partials included, at every level, and
// its moistureAt.
TEST(SimdPaths, TheContinentsScalarPathIsThePerPointFunction) {
  const TerrainParams p = continentsParams(38);
  const Terrain terrain(7, p);
  const Continents continents(7);
  const int n = p.cellsPerTile + 1;
  for (const TileKey& key : {TileKey{0, -2, 3}, TileKey{3, 1, -1}, TileKey{9, 0, 0}, tileAt(p, 1e8, 1e8, 1)}) {
    TileMesh m;
    TileScratch s;
    terrain.buildTile(key, m, s, SimdPath::Scalar);
    const double step = tileSize(p, key.level) / p.cellsPerTile;
    const int octaves = Continents::detailOctavesAt(key.level), coarser = Continents::detailOctavesAt(key.level + 1);
    const int tint = std::min(octaves, Continents::kColourOctaves);
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        const double x = m.origin.x + c * step, z = m.origin.z + r * step;
        NoiseSample partials[Continents::kDetailOctaves + 1];
        const NoiseSample e = continents.sample(x, z, octaves, partials);
        const std::size_t i = static_cast<std::size_t>(r) * n + c;
        SCOPED_TRACE(where(key, p.cellsPerTile) + " vertex " + std::to_string(c) + ", " + std::to_string(r));
        ASSERT_EQ(0, std::memcmp(&s.value[i], &e.value, sizeof(double)));
        ASSERT_EQ(0, std::memcmp(&s.ddx[i], &e.ddx, sizeof(double)));
        ASSERT_EQ(0, std::memcmp(&s.ddz[i], &e.ddz, sizeof(double)));
        ASSERT_EQ(0, std::memcmp(&s.coarseDdx[i], &partials[coarser].ddx, sizeof(double)));
        ASSERT_EQ(0, std::memcmp(&s.coarseDdz[i], &partials[coarser].ddz, sizeof(double)));
        ASSERT_EQ(s.coarseHeights[i], static_cast<float>(partials[coarser].value));
        ASSERT_EQ(0, std::memcmp(&s.tintValue[i], &partials[tint].value, sizeof(double)));
        ASSERT_EQ(0, std::memcmp(&s.tintDdx[i], &partials[tint].ddx, sizeof(double)));
        ASSERT_EQ(0, std::memcmp(&s.tintDdz[i], &partials[tint].ddz, sizeof(double)));
        ASSERT_EQ(s.moisture[i], static_cast<float>(continents.moistureAt(x, z)));
      }
    }
  }
}

std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

TEST(SimdPaths, TheScalarPathIsThePerPointFunctionAtEveryVertex) {
  TerrainParams p;
  p.cellsPerTile = 38;
  const Terrain terrain(7, p);
  const int n = p.cellsPerTile + 1;
  const std::size_t stride = rowStride(n);
  for (const TileKey& key : {TileKey{0, -2, 3}, TileKey{4, 1, -1}, TileKey{7, -1, 0}, tileAt(p, 1e8, 1e8, 1),
                             tileAt(p, -1e8, 1e8, 0), tileAt(p, 1e10, -1e10, 2)}) {
    TileMesh m;
    TileScratch s;
    terrain.buildTile(key, m, s, SimdPath::Scalar);
    const double step = tileSize(p, key.level) / p.cellsPerTile;
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        const double x = m.origin.x + c * step, z = m.origin.z + r * step;
        const NoiseSample e = terrain.sample(x, z);
        const std::size_t j = static_cast<std::size_t>(r) * stride + c;
        ASSERT_EQ(0, std::memcmp(&s.value[j], &e.value, sizeof(double))) << where(key, p.cellsPerTile) << " vertex " << c << ", " << r;
        ASSERT_EQ(0, std::memcmp(&s.ddx[j], &e.ddx, sizeof(double)));
        ASSERT_EQ(0, std::memcmp(&s.ddz[j], &e.ddz, sizeof(double)));
        const TerrainVertex& v = m.vertices[static_cast<std::size_t>(r) * n + c];
        const glm::vec3 nrm = terrain.normalAt(x, z);
        ASSERT_EQ(v.py, static_cast<float>(e.value));
        ASSERT_EQ(v.nx, nrm.x);
        ASSERT_EQ(v.ny, nrm.y);
        ASSERT_EQ(v.nz, nrm.z);
        const glm::vec3 col = terrainLandColour(v.py, 1.0f - nrm.y);
        ASSERT_EQ(v.r, toByte(col.r));
        ASSERT_EQ(v.g, toByte(col.g));
        ASSERT_EQ(v.b, toByte(col.b));
        ASSERT_EQ(v.a, 255);
      }
    }
  }
}

// The per-vertex step alone on values a tile seldom has: the bands' edges exactly, zeros of both
// signs, flat and near-vertical ground, heights far below and above the bands.
TEST(SimdPaths, FinishAgreesOnTheBandsEdgesAndZeros) {
  std::vector<double> value, ddx, ddz;
  const double heights[] = {0.0, -0.0, 2.0, 6.0, 30.0, 35.0, 50.0, 55.0, 32.5, 52.5, 4.0, -500.0, 3000.0, 1e-30, 29.999999};
  const double slopes[] = {0.0, -0.0, 0.3, -0.3, 0.75, 1.0, -2.0, 5.0, 1e3, 1e-8, 0.8819171036881969};
  for (const double h : heights) {
    for (const double gx : slopes) {
      for (const double gz : slopes) {
        value.push_back(h);
        ddx.push_back(gx);
        ddz.push_back(gz);
      }
    }
  }
  const auto pad = [&] {
    while (value.size() % classic_kernel::kVertexBlock != 0) {
      value.push_back(1.0);
      ddx.push_back(0.0);
      ddz.push_back(0.0);
    }
  };
  pad();
  // Whole lane groups of one height on gentle and on steep ground: the kernels' shortcut where every
  // vertex of the lanes is in one band (finishLanes), at the bands' edges too.
  for (const double h : heights) {
    for (const double slope : {0.0, 0.2, 0.6, 0.8819171036881969}) {
      for (int i = 0; i < classic_kernel::kVertexBlock; ++i) {
        value.push_back(h);
        ddx.push_back(slope);
        ddz.push_back(-0.5 * slope);
      }
    }
  }
  pad();
  const int count = static_cast<int>(value.size());
  struct Out {
    std::vector<float> h, nx, ny, nz;
    std::vector<std::uint32_t> rgba;
    explicit Out(std::size_t n) : h(n), nx(n), ny(n), nz(n), rgba(n) {}
    classic_kernel::VertexOut view() { return {h.data(), nx.data(), ny.data(), nz.data(), rgba.data()}; }
  };
  const classic_kernel::ClassicColourTable colours = classicColourTable();
  Out scalar(value.size());
  classic_kernel::kernelFor(SimdPath::Scalar).finish(value.data(), ddx.data(), ddz.data(), count, colours, scalar.view());
  // The scalar kernel is glm's normalize and terrainLandColour.
  for (std::size_t i = 0; i < value.size(); ++i) {
    const glm::vec3 nrm = glm::normalize(glm::vec3(static_cast<float>(-ddx[i]), 1.0f, static_cast<float>(-ddz[i])));
    ASSERT_EQ(std::memcmp(&scalar.nx[i], &nrm.x, 4) | std::memcmp(&scalar.ny[i], &nrm.y, 4) | std::memcmp(&scalar.nz[i], &nrm.z, 4), 0) << i;
    const glm::vec3 col = terrainLandColour(static_cast<float>(value[i]), 1.0f - nrm.y);
    ASSERT_EQ(scalar.rgba[i], toByte(col.r) | toByte(col.g) << 8 | toByte(col.b) << 16 | 0xff000000u) << i;
  }
  for (const SimdPath path : simdPaths()) {
    Out simd(value.size());
    classic_kernel::kernelFor(path).finish(value.data(), ddx.data(), ddz.data(), count, colours, simd.view());
    for (std::size_t i = 0; i < value.size(); ++i) {
      SCOPED_TRACE(std::string(simdPathName(path)) + ": height " + std::to_string(value[i]) + ", gradient " +
                   std::to_string(ddx[i]) + ", " + std::to_string(ddz[i]));
      ASSERT_EQ(0, std::memcmp(&simd.h[i], &scalar.h[i], 4));
      ASSERT_EQ(0, std::memcmp(&simd.nx[i], &scalar.nx[i], 4));
      ASSERT_EQ(0, std::memcmp(&simd.ny[i], &scalar.ny[i], 4));
      ASSERT_EQ(0, std::memcmp(&simd.nz[i], &scalar.nz[i], 4));
      ASSERT_EQ(simd.rgba[i], scalar.rgba[i]);
    }
  }
}

}  // namespace
}  // namespace sky
