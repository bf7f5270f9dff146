// The continents' erosion filter (--erosion on, core/terrain/erosion.h): its golden hash (the same
// natively and in WebAssembly), the exact gradient, tiles from the one height function at every
// level with the next level's heights for the morph, the sea and the flats untouched, classic
// unchanged, and the measure of how eroded the slopes look: curvature across the slope against
// curvature along it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/terrain/terrain.h"
#include "core/math/fnv.h"
#include "support/gradient_check.h"
#include "support/mesh_surface.h"

namespace sky {
namespace {

TerrainParams erodedParams(bool erosion = true) {
  TerrainParams p;
  p.preset = TerrainPreset::Continents;
  p.erosion = erosion;
  return p;
}

TileMesh build(const Terrain& t, const TileKey& key) {
  TileMesh m;
  TileScratch s;
  t.buildTile(key, m, s);
  return m;
}

// Heights and gradients on a 24 x 24 grid 200 km across, a few points 1e8 m out, and two tiles'
// vertices (heights, normals, colours, coarse heights).
std::uint64_t hashEroded(std::uint32_t seed) {
  const Terrain terrain(seed, erodedParams());
  std::uint64_t h = 1469598103934665603ull;
  const auto put = [&](const NoiseSample& s) {
    h = fnv(h, &s.value, sizeof s.value);
    h = fnv(h, &s.ddx, sizeof s.ddx);
    h = fnv(h, &s.ddz, sizeof s.ddz);
  };
  for (int j = -12; j < 12; ++j) {
    for (int i = -12; i < 12; ++i) put(terrain.sample(i * 8311.25 + 0.125, j * 8123.5 - 0.375));
  }
  for (int i = 0; i < 8; ++i) put(terrain.sample(1e8 + i * 13.7, 1e8 - i * 7.3));
  for (const TileKey key : {TileKey{0, -3, 5}, TileKey{5, 2, -1}}) {
    const TileMesh m = build(terrain, key);
    h = fnv(h, m.vertices.data(), m.vertices.size() * sizeof(TerrainVertex));
  }
  return h;
}

TEST(Erosion, GoldenHashIsIdenticalOnEveryTarget) {
  // Computed once and committed: the native run and the WebAssembly run under Node must both
  // reproduce it bit for bit. The uneroded continents keep their own (test_continents.cpp).
  EXPECT_EQ(hashEroded(42), 0x617debad88c16319ull) << std::hex << "got 0x" << hashEroded(42);
}

TEST(Erosion, ChangesTheContinentsSlopesButNotTheSeaOrClassic) {
  const Terrain eroded(42, erodedParams()), plain(42, erodedParams(false));
  const Continents land(42);
  // Classic is the original design's FBM whatever the setting.
  TerrainParams classicEroded;
  classicEroded.erosion = true;
  const Terrain classic(42), classicWithFlag(42, classicEroded);
  int changed = 0, slopes = 0, deepSea = 0;
  for (int i = 0; i < 4000; ++i) {
    const double x = -300000.0 + i * 151.37, z = 250000.0 - i * 127.93;
    const NoiseSample a = eroded.sample(x, z), b = plain.sample(x, z);
    EXPECT_EQ(classic.heightAt(x, z), classicWithFlag.heightAt(x, z));
    const double slope = std::hypot(b.ddx, b.ddz);
    if (b.value < -900.0) {
      // Far under the sea no corner has a gully: the heights are the land's bits, its detail down
      // to Erosion::kLandOctaves.
      EXPECT_EQ(a.value, land.sample(x, z, Erosion::kLandOctaves).value) << x << "," << z;
      ++deepSea;
    } else if (b.value > 50.0 && slope > 0.2) {
      ++slopes;
      changed += std::fabs(a.value - b.value) > 0.5;
    }
  }
  EXPECT_GT(deepSea, 100);
  EXPECT_GT(slopes, 200);
  EXPECT_GT(changed, slopes * 3 / 4) << "gullies and spurs on most land slopes";
}

TEST(Erosion, GradientMatchesCentralDifferences) {
  // Each corner's direction and depth are its own constants, so the gradient is the blend's exact
  // derivative: a difference quotient with a 1 mm step agrees, on steep ground too.
  const GradientCheck c = checkGradient(Terrain(42, erodedParams()), 1500);
  std::printf("worst gradient error %.2g (%d of 1500 points steeper than 0.5)\n", c.worst, c.steep);
  EXPECT_LT(c.worst, 1e-4);
  EXPECT_GT(c.steep, 15);
}

TEST(Erosion, TileVerticesAreTheirLevelsHeightsAndTheParentsForTheMorph) {
  // A tile of level L evaluates Erosion::octavesFor(its detail octaves) gullies: its heights are
  // sampleAtLevel(L)'s bit for bit, its coarse heights the parent tile's at the vertices they share.
  const Terrain terrain(1, erodedParams());
  const Continents land(1);
  const TerrainParams& p = terrain.params();
  const int n = p.cellsPerTile + 1;
  // A range 1433 m up at (167 km, -397 km), at levels 0, 3 and 6.
  for (const TileKey key : {TileKey{0, 1304, -3102}, TileKey{3, 163, -388}, TileKey{6, 20, -49}}) {
    const TileMesh m = build(terrain, key);
    const TileMesh parent = build(terrain, tileAt(p, m.origin.x + 1.0, m.origin.z + 1.0, key.level + 1));
    const double step = tileSize(p, key.level) / p.cellsPerTile;
    int eroded = 0;
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        const TerrainVertex& v = m.vertices[static_cast<std::size_t>(r * n + c)];
        const double x = m.origin.x + c * step, z = m.origin.z + r * step;
        if ((r * n + c) % 7 == 0) {
          const NoiseSample s = terrain.sampleAtLevel(x, z, key.level);
          ASSERT_EQ(v.py, static_cast<float>(s.value)) << key.level << " " << c << "," << r;
          eroded += s.value != land.sample(x, z, Continents::detailOctavesAt(key.level)).value;
        }
        if (r % 2 == 0 && c % 2 == 0) {
          const int pc = static_cast<int>(std::lround((x - parent.origin.x) / (2 * step)));
          const int pr = static_cast<int>(std::lround((z - parent.origin.z) / (2 * step)));
          ASSERT_EQ(v.coarseHeight, parent.vertices[static_cast<std::size_t>(pr * n + pc)].py) << key.level;
        }
        ASSERT_NEAR(v.coarseHeight, meshSurface(parent, p, x, z), 1e-3) << key.level << " " << c << "," << r;
      }
    }
    EXPECT_GT(eroded, 0) << "level " << key.level << " is eroded";
  }
}

TEST(Erosion, GridsAreTheTilesHeights) {
  // Terrain::sampleGrid (the heightmap export, the measure below) samples as a tile does.
  const Terrain terrain(3, erodedParams());
  TileScratch s;
  std::vector<double> heights;
  const double x0 = 40000.25, z0 = -70000.5, step = 16.0;
  terrain.sampleGrid(x0, z0, step, 70, 3, 2, heights, s);
  ASSERT_EQ(heights.size(), 210u);
  for (int i = 0; i < 210; i += 11) {
    const int c = i % 70, r = i / 70;
    EXPECT_EQ(heights[static_cast<std::size_t>(i)], terrain.sampleAtLevel(x0 + c * step, z0 + r * step, 2).value);
  }
}

TEST(Erosion, TilesAfterTheirNeighboursAreTheTilesBuiltAlone) {
  // The corners' memo (ErosionCorners) keeps what neighbouring tiles computed; it never changes a
  // result: a block of tiles built in one scratch, row by row, are bit for bit each tile built in a
  // fresh one. And a memo filled by another seed's world at the same address is not used.
  TileScratch shared;
  for (const std::uint32_t seed : {1u, 2u}) {
    const Terrain terrain(seed, erodedParams());
    for (const int level : {0, 3}) {
      const TileKey corner = tileAt(terrain.params(), -60000.0, -16000.0, level);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          const TileKey key{level, corner.x + c, corner.z + r};
          TileMesh after;
          terrain.buildTile(key, after, shared);
          const TileMesh alone = build(terrain, key);
          ASSERT_EQ(0, std::memcmp(after.vertices.data(), alone.vertices.data(), alone.vertices.size() * sizeof(TerrainVertex)))
              << "seed " << seed << ", level " << level << ", tile " << c << ", " << r;
        }
      }
    }
  }
}

TEST(Erosion, SedimentLiesOnValleyFloorsNotOnSlopesSummitsOrPlains) {
  EXPECT_GT(Erosion::colourSediment(400.0, 0.01, 520.0), 0.5) << "a flat floor 120 m below the land around";
  EXPECT_EQ(Erosion::colourSediment(400.0, 0.2, 520.0), 0.0) << "a slope";
  EXPECT_EQ(Erosion::colourSediment(900.0, 0.01, 700.0), 0.0) << "a flat summit above the land around";
  EXPECT_EQ(Erosion::colourSediment(100.0, 0.01, 105.0), 0.0) << "a plain, level with the land around";
  // In the range at (167 km, -397 km) some vertices of a level-3 tile's neighbourhood are on floors.
  const Terrain terrain(1, erodedParams());
  int floors = 0, lighter = 0;
  for (std::int64_t tx = 160; tx < 166; ++tx) {
    for (std::int64_t tz = -391; tz < -385; ++tz) {
      const TileMesh eroded = build(terrain, {3, tx, tz}), plain = build(Terrain(1, erodedParams(false)), {3, tx, tz});
      for (std::size_t i = 0; i < eroded.vertices.size(); ++i) {
        const double slope = std::sqrt(1.0 / (eroded.vertices[i].ny * eroded.vertices[i].ny) - 1.0);
        if (slope > 0.02 || eroded.vertices[i].py < 50.0) continue;
        ++floors;
        lighter += eroded.vertices[i].r + eroded.vertices[i].g > plain.vertices[i].r + plain.vertices[i].g + 8;
      }
    }
  }
  std::printf("%d flat vertices, %d of them lighter with erosion\n", floors, lighter);
  EXPECT_GT(lighter, 0);
}

// The measure of an eroded look: on land slopes (above 0.1) of a grid of `cell` metres, with t the
// unit gradient and n across it, RMS(n^T H n) / RMS(t^T H t) of the heights' Hessian H by central
// differences. Isotropic noise gives about 1; gullies and spurs curve the ground across the slope.
// The grid is the level whose cells are that size, as the level of detail draws it.
double acrossOverAlong(const Terrain& terrain, const std::vector<glm::dvec2>& windows, int level, long& points) {
  const double cell = terrain.params().cellSize * std::ldexp(1.0, level);
  const int n = static_cast<int>(4000.0 / cell) + 1;
  TileScratch s;
  std::vector<double> h;
  double across = 0.0, along = 0.0;
  points = 0;
  for (const glm::dvec2& w : windows) {
    terrain.sampleGrid(w.x, w.y, cell, n, n, level, h, s);
    const auto at = [&](int c, int r) { return h[static_cast<std::size_t>(r) * n + c]; };
    for (int r = 1; r + 1 < n; ++r) {
      for (int c = 1; c + 1 < n; ++c) {
        if (at(c, r) <= 0.0) continue;
        const double gx = (at(c + 1, r) - at(c - 1, r)) / (2 * cell), gz = (at(c, r + 1) - at(c, r - 1)) / (2 * cell);
        const double g = std::hypot(gx, gz);
        if (g <= 0.1) continue;
        const double hxx = (at(c + 1, r) - 2 * at(c, r) + at(c - 1, r)) / (cell * cell);
        const double hzz = (at(c, r + 1) - 2 * at(c, r) + at(c, r - 1)) / (cell * cell);
        const double hxz = (at(c + 1, r + 1) - at(c + 1, r - 1) - at(c - 1, r + 1) + at(c - 1, r - 1)) / (4 * cell * cell);
        const double tx = gx / g, tz = gz / g, nx = -tz, nz = tx;
        const double a = nx * nx * hxx + 2 * nx * nz * hxz + nz * nz * hzz;
        const double b = tx * tx * hxx + 2 * tx * tz * hxz + tz * tz * hzz;
        across += a * a;
        along += b * b;
        ++points;
      }
    }
  }
  return std::sqrt(across / along);
}

TEST(Erosion, SlopesCurveMoreAcrossThanAlong) {
  // Eight windows of 4 km x 4 km on land (the first eight points above 300 m of a 20 km grid).
  const Terrain plain(1, erodedParams(false)), eroded(1, erodedParams());
  std::vector<glm::dvec2> windows;
  for (int j = 0; j < 40 && windows.size() < 8; ++j) {
    for (int i = 0; i < 40 && windows.size() < 8; ++i) {
      const double x = -400000.0 + i * 20000.0 + 7000.0, z = -400000.0 + j * 20000.0 + 3000.0;
      if (plain.heightAt(x, z) > 300.0) windows.push_back({x - 2000.0, z - 2000.0});
    }
  }
  ASSERT_EQ(windows.size(), 8u);
  for (int level = 2; level <= 4; ++level) {
    long offPoints = 0, onPoints = 0;
    const double off = acrossOverAlong(plain, windows, level, offPoints);
    const double on = acrossOverAlong(eroded, windows, level, onPoints);
    std::printf("%2.0f m cells: across / along %.3f without erosion (%ld points), %.3f with it (%ld points)\n",
                plain.params().cellSize * std::ldexp(1.0, level), off, offPoints, on, onPoints);
    ASSERT_GT(offPoints, 10000 >> (2 * (level - 2)));
    if (level == 2) {
      EXPECT_GT(off, 0.7) << "isotropic noise: about 1";
      EXPECT_LT(off, 1.1) << "isotropic noise: about 1";
      EXPECT_GE(on, 1.3) << "eroded slopes curve across more than along";
      EXPECT_GT(on, 1.3 * off);
    }
  }
}

}  // namespace
}  // namespace sky
