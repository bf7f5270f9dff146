// The continents preset: its own golden hash (the same natively and in WebAssembly), the exact
// gradient, smoothness 1e8 m out, tiles built from the one height function, the colours, and
// statistics of a 1000 km x 1000 km sample (land, heights, snow, steep ground).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include <glm/geometric.hpp>

#include "core/terrain/terrain.h"
#include "core/terrain/terrain_colour.h"
#include "support/gradient_check.h"
#include "support/mesh_surface.h"

namespace sky {
namespace {

TerrainParams continentsParams() {
  TerrainParams p;
  p.preset = TerrainPreset::Continents;
  return p;
}

TileMesh build(const Terrain& t, const TileKey& key) {
  TileMesh m;
  TileScratch s;
  t.buildTile(key, m, s);
  return m;
}

// 1 - normal.y, as the tiles compute it for the colours.
float steepnessOf(const NoiseSample& s) {
  return 1.0f - glm::normalize(glm::vec3(static_cast<float>(-s.ddx), 1.0f, static_cast<float>(-s.ddz))).y;
}

// FNV-1a over exact bits.
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  }
  void number(double v) { bytes(&v, sizeof v); }
};

// Heights, gradients and moisture on a 64 x 64 grid 300 km across (coasts, plains and ranges),
// a few points 1e8 m out, and two tiles' vertices (heights, normals, colours, coarse heights).
std::uint64_t hashContinents(std::uint32_t seed) {
  const Terrain terrain(seed, continentsParams());
  Fnv f;
  for (int j = -32; j < 32; ++j) {
    for (int i = -32; i < 32; ++i) {
      const double x = i * 4637.25 + 0.125, z = j * 4711.5 - 0.375;
      const NoiseSample s = terrain.sample(x, z);
      f.number(s.value);
      f.number(s.ddx);
      f.number(s.ddz);
      f.number(terrain.moistureAt(x, z));
    }
  }
  for (int i = 0; i < 16; ++i) {
    const NoiseSample s = terrain.sample(1e8 + i * 13.7, 1e8 - i * 7.3);
    f.number(s.value);
    f.number(s.ddx);
    f.number(s.ddz);
  }
  for (const TileKey key : {TileKey{0, -3, 5}, TileKey{6, 2, -1}}) {
    const TileMesh m = build(terrain, key);
    f.bytes(m.vertices.data(), m.vertices.size() * sizeof(TerrainVertex));
  }
  return f.h;
}

TEST(Continents, GoldenHashIsIdenticalOnEveryTarget) {
  // Computed once and committed: the native run and the WebAssembly run under Node must both
  // reproduce it bit for bit. If the continents change on purpose, update the value (classic
  // has its own, in test_noise.cpp, which must never change). The tiles' vertices are in it: their
  // colour is the land under the beach, their alpha the moisture.
  EXPECT_EQ(hashContinents(42), 0x844ab7761544137dull) << std::hex << "got 0x" << hashContinents(42);
}

TEST(Continents, IsTheTerrainOfItsPresetAndDiffersFromClassic) {
  const Terrain continents(42, continentsParams());
  const Terrain classic(42);
  const Continents direct(42);
  int different = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = i * 977.0, z = i * -531.0;
    EXPECT_EQ(continents.heightAt(x, z), direct.height(x, z));
    different += continents.heightAt(x, z) != classic.heightAt(x, z);
  }
  EXPECT_EQ(different, 100);
  EXPECT_EQ(classic.moistureAt(10.0, 20.0), 0.5) << "classic has no moisture";
}

TEST(Continents, GradientMatchesCentralDifferences) {
  // Up to the mountains' crests (a crease on purpose, which these points miss), the gradient is
  // the exact derivative of the height, the damping's share included. The difference quotient
  // with a 1 mm step is good to about 1e-6 here; measured worst 1e-6 over 200 000 points.
  const GradientCheck c = checkGradient(Terrain(42, continentsParams()), 3000);
  EXPECT_LT(c.worst, 1e-4);
  EXPECT_GT(c.steep, 30) << "the sample reaches steep ground, where the damping acts";
}

TEST(Continents, HeightsAreSmoothAndTheGradientExact1e8MetresOut) {
  // Lattice cells are int64 plus a fraction per octave, as classic's: 1e8 m out, on a mountain
  // flank (2584 m, slope 0.43), the heights along a 20 m line 10 cm apart bend no more than the
  // finest octave does (second differences under 5 cm; measured 4.5 mm; float quantisation there
  // would be metres), they agree with the integral of their own analytic gradient to millimetres
  // (measured 0.05 mm), and that gradient with central differences (measured 4e-6).
  const Terrain terrain(42, continentsParams());
  const double x0 = 1e8 + 85000.0, z0 = 1e8, dx = 0.1, dz = 0.05;
  std::vector<NoiseSample> line;
  for (int i = 0; i <= 200; ++i) line.push_back(terrain.sample(x0 + i * dx, z0 + i * dz));
  ASSERT_GT(line[0].value, 1500.0) << "a place in a range, where every layer counts";
  double worstBend = 0.0, integral = line[0].value;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (i + 1 < line.size()) worstBend = std::max(worstBend, std::fabs(line[i + 1].value - 2 * line[i].value + line[i - 1].value));
    integral += 0.5 * ((line[i - 1].ddx + line[i].ddx) * dx + (line[i - 1].ddz + line[i].ddz) * dz);
  }
  EXPECT_LT(worstBend, 0.05);
  EXPECT_NEAR(integral, line.back().value, 0.005);
  const double e = 2e-3;
  for (int i = 0; i < 50; ++i) {
    const double x = x0 + i * 37.1, z = z0 - i * 53.9;
    const NoiseSample s = terrain.sample(x, z);
    EXPECT_NEAR(s.ddx, (terrain.heightAt(x + e, z) - terrain.heightAt(x - e, z)) / (2 * e), 1e-4);
    EXPECT_NEAR(s.ddz, (terrain.heightAt(x, z + e) - terrain.heightAt(x, z - e)) / (2 * e), 1e-4);
  }
  // The mesh there is as regular as near the origin (its vertices are local floats).
  const TileMesh m = build(terrain, tileAt(terrain.params(), x0, z0));
  for (int c = 0; c < terrain.params().cellsPerTile; ++c) {
    EXPECT_NEAR(m.vertices[static_cast<std::size_t>(c + 1)].px - m.vertices[static_cast<std::size_t>(c)].px,
                terrain.params().cellSize, 1e-4);
  }
}

TEST(Continents, TileVerticesAreTheirLevelsHeightsBitForBit) {
  // A tile of level L evaluates Continents::detailOctavesAt(L) detail octaves (level 0: all, so
  // heightAt); its colours see at most kColourOctaves of them.
  const Terrain terrain(7, continentsParams());
  const Continents direct(7);
  const int n = terrain.params().cellsPerTile + 1;
  for (const TileKey key : {TileKey{0, -3, 5}, TileKey{4, 11, -2}, TileKey{8, 0, 1}}) {
    const TileMesh m = build(terrain, key);
    ASSERT_EQ(m.vertices.size(), static_cast<std::size_t>(n * n));
    const double step = tileSize(terrain.params(), key.level) / terrain.params().cellsPerTile;
    const int octaves = Continents::detailOctavesAt(key.level);
    for (int r = 0; r < n; r += 4) {
      for (int c = 0; c < n; c += 3) {
        const TerrainVertex& v = m.vertices[static_cast<std::size_t>(r * n + c)];
        const double x = m.origin.x + c * step, z = m.origin.z + r * step;
        const NoiseSample s = terrain.sampleAtLevel(x, z, key.level);
        EXPECT_EQ(v.py, static_cast<float>(s.value));
        if (key.level == 0) {
          EXPECT_EQ(v.py, static_cast<float>(terrain.heightAt(x, z)));
        }
        const glm::vec3 nrm = glm::normalize(glm::vec3(static_cast<float>(-s.ddx), 1.0f, static_cast<float>(-s.ddz)));
        EXPECT_EQ(v.nx, nrm.x);
        EXPECT_EQ(v.nz, nrm.z);
        // The land under the beach (terrain.frag draws the beach), from the colours' octaves; the
        // moisture in alpha.
        const NoiseSample tint = direct.sample(x, z, std::min(octaves, Continents::kColourOctaves));
        const float moisture = static_cast<float>(terrain.moistureAt(x, z));
        const glm::vec3 colour = continentsLandColour(static_cast<float>(tint.value), steepnessOf(tint), moisture);
        EXPECT_NEAR(v.r, colour.r * 255.0f, 0.51f);
        EXPECT_NEAR(v.g, colour.g * 255.0f, 0.51f);
        EXPECT_NEAR(v.a, moisture * 255.0f, 0.51f);
      }
    }
  }
}

TEST(Continents, CoarseHeightIsTheParentsMeshThoughItHasFewerOctaves) {
  // The morph's target is the parent tile's surface, which evaluates one octave fewer: at the
  // vertices the parent shares, its heights bit for bit (no crack where the levels meet), between
  // them its triangles. Up to level 10, where no detail octave is left.
  const Terrain terrain(11, continentsParams());
  const TerrainParams& p = terrain.params();
  const int n = p.cellsPerTile + 1;
  for (const TileKey& child : {TileKey{0, -3, 5}, TileKey{0, 900, -70}, TileKey{2, 1, 1}, TileKey{5, -2, 3},
                               TileKey{9, 0, 0}, TileKey{10, -1, 0}}) {
    const TileMesh m = build(terrain, child);
    const TileMesh parent = build(terrain, tileAt(p, m.origin.x + 1.0, m.origin.z + 1.0, child.level + 1));
    const double step = tileSize(p, child.level) / p.cellsPerTile;
    int differs = 0;
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        const TerrainVertex& v = m.vertices[static_cast<std::size_t>(r * n + c)];
        const double x = m.origin.x + c * step, z = m.origin.z + r * step;
        if (r % 2 == 0 && c % 2 == 0) {
          const int pc = static_cast<int>(std::lround((x - parent.origin.x) / (2 * step)));
          const int pr = static_cast<int>(std::lround((z - parent.origin.z) / (2 * step)));
          ASSERT_EQ(v.coarseHeight, parent.vertices[static_cast<std::size_t>(pr * n + pc)].py)
              << "level " << child.level << " vertex " << c << "," << r;
          differs += v.coarseHeight != v.py;
        }
        ASSERT_NEAR(v.coarseHeight, meshSurface(parent, p, x, z), 1e-3) << child.level << " " << c << "," << r;
      }
    }
    if (child.level < Continents::kDetailOctaves) {
      EXPECT_GT(differs, 0) << "level " << child.level << ": the parent leaves an octave out";
    } else {
      EXPECT_EQ(differs, 0) << "no octave left to leave out";
    }
  }
}

TEST(Continents, CoarseLevelsAreTheFineWorldUpToTheOmittedOctaves) {
  // Level L leaves out the finest L detail octaves: its height is the full one give or take their
  // amplitudes times the roughness's maximum (the noise stays within about [-1, 1], the damping
  // weight within [0, 1]). The bound is met, and approached: the octaves really are left out.
  const Terrain terrain(2024, continentsParams());
  for (int level = 1; level <= Continents::kDetailOctaves; ++level) {
    double bound = 0.0;
    for (int i = Continents::detailOctavesAt(level); i < Continents::kDetailOctaves; ++i) bound += Continents::detailAmplitude(i);
    bound *= Continents::kMaxRoughness;
    double worst = 0.0;
    for (int i = 0; i < 4000; ++i) {
      const double x = -400000.0 + i * 197.31, z = 350000.0 - i * 171.77;
      worst = std::max(worst, std::fabs(terrain.sampleAtLevel(x, z, level).value - terrain.heightAt(x, z)));
    }
    std::printf("level %d: %d detail octaves, height within %.2f m of the finest (bound %.2f m)\n", level,
                Continents::detailOctavesAt(level), worst, bound);
    EXPECT_LE(worst, bound) << "level " << level;
    EXPECT_GT(worst, 0.1 * bound) << "level " << level;
  }
  EXPECT_EQ(Continents::detailOctavesAt(0), Continents::kDetailOctaves);
  EXPECT_EQ(Continents::detailOctavesAt(3), Continents::kDetailOctaves - 3);
  EXPECT_EQ(Continents::detailOctavesAt(12), 0);
}

TEST(Continents, ColoursAreTheSameAtEveryLevelUpToThree) {
  // A point that tiles of levels 0 to 3 share (a corner of the level-3 tile) has one colour in
  // all of them: a patch's colours do not change as it hands over to its parent.
  const Terrain terrain(5, continentsParams());
  const TerrainParams& p = terrain.params();
  int compared = 0;
  for (std::int64_t tx = -20; tx < 20; tx += 3) {
    const TileKey top{3, tx, 7 - tx};
    const glm::dvec3 corner = tileOrigin(p, top);
    const TerrainVertex first = build(terrain, top).vertices[0];
    for (int level = 0; level < 3; ++level) {
      const TerrainVertex v = build(terrain, tileAt(p, corner.x, corner.z, level)).vertices[0];
      EXPECT_EQ(v.r, first.r);
      EXPECT_EQ(v.g, first.g);
      EXPECT_EQ(v.b, first.b);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 42);
}

TEST(Continents, NeighbouringTilesShareTheirEdges) {
  const Terrain terrain(3, continentsParams());
  const int n = terrain.params().cellsPerTile + 1;
  const TileMesh a = build(terrain, {0, 40, -7});
  const TileMesh east = build(terrain, {0, 41, -7});
  for (int i = 0; i < n; ++i) {
    const TerrainVertex& va = a.vertices[static_cast<std::size_t>(i * n + n - 1)];
    const TerrainVertex& vb = east.vertices[static_cast<std::size_t>(i * n)];
    EXPECT_EQ(va.py, vb.py);
    EXPECT_EQ(va.coarseHeight, vb.coarseHeight);
    EXPECT_EQ(va.nx, vb.nx);
    EXPECT_EQ(va.nz, vb.nz);
  }
}

TEST(Continents, MoistureIsALargeScaleFieldInZeroToOne) {
  const Terrain terrain(42, continentsParams());
  double lo = 1.0, hi = 0.0, worstStep = 0.0;
  double previous = terrain.moistureAt(0.0, 0.0);
  for (int i = 1; i <= 2000; ++i) {
    const double m = terrain.moistureAt(i * 250.0, i * 90.0);  // 530 km, 266 m apart
    lo = std::min(lo, m);
    hi = std::max(hi, m);
    worstStep = std::max(worstStep, std::fabs(m - previous));
    previous = m;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_LT(lo, 0.2) << "dry places";
  EXPECT_GT(hi, 0.8) << "wet places";
  EXPECT_LT(worstStep, 0.05) << "no patchwork";
}

TEST(ContinentsColours, BeachesGrassForestRockAndSnowWhereTheyBelong) {
  using namespace colours;
  using namespace continentsColours;
  const auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 0.03f; };
  EXPECT_TRUE(near(continentsColour(1.0f, 0.0f, 0.5f), kSand)) << "a flat beach";
  EXPECT_FALSE(near(continentsColour(1.0f, 0.3f, 0.5f), kSand)) << "no sand on a steep coast";
  EXPECT_TRUE(near(continentsColour(-3.0f, 0.0f, 0.5f), kWetSand)) << "the coast's drowned vertices are wet sand";
  EXPECT_TRUE(near(continentsColour(300.0f, 0.0f, 0.05f), kDryGrass));
  EXPECT_TRUE(near(continentsColour(300.0f, 0.0f, 0.5f), kGrass));
  EXPECT_TRUE(near(continentsColour(300.0f, 0.0f, 0.95f), kForest));
  EXPECT_TRUE(near(continentsColour(2000.0f, 0.0f, 0.5f), kAlpine)) << "above the tree line";
  EXPECT_TRUE(near(continentsColour(300.0f, 0.5f, 0.5f), kDarkRock)) << "a cliff";
  EXPECT_TRUE(near(continentsColour(3000.0f, 0.0f, 0.5f), kSnow));
  EXPECT_TRUE(near(continentsColour(3000.0f, 0.5f, 0.5f), kDarkRock)) << "no snow on a high cliff";
  EXPECT_EQ(continentsSnow(1900.0f, 0.0f, 1.0f), 0.0f) << "no snow below the snow line";
  // The beach is drawn per fragment over the land colour the vertices carry.
  EXPECT_TRUE(near(continentsLandColour(1.0f, 0.0f, 0.5f), kGrass)) << "under the sand: the land";
  EXPECT_TRUE(near(continentsLandColour(-3.0f, 0.0f, 0.95f), kForest)) << "drowned vertices carry the land too";
  EXPECT_EQ(continentsBeach(1.0f, 0.0f, 0.5f), 1.0f);
  EXPECT_GT(continentsBeach(4.0f, 0.0f, 0.0f), continentsBeach(4.0f, 0.0f, 1.0f)) << "dry: wider beaches";
  EXPECT_EQ(continentsBeach(1.0f, 0.3f, 0.5f), 0.0f) << "none on a steep coast";
  EXPECT_TRUE(near(continentsSand(-3.0f), kWetSand));
  for (float h = -5.0f; h < 3000.0f; h += 0.25f) {
    for (const float s : {0.0f, 0.15f, 0.4f}) {
      const glm::vec3 whole = glm::mix(continentsLandColour(h, s, 0.3f), continentsSand(h), continentsBeach(h, s, 0.3f));
      EXPECT_EQ(whole, continentsColour(h, s, 0.3f)) << h << " " << s;
    }
  }
  EXPECT_GT(continentsSnow(2300.0f, 0.0f, 1.0f), continentsSnow(2300.0f, 0.0f, 0.0f)) << "wet: a lower snow line";
  // No jumps: small steps in height, slope or moisture change the colour a little.
  for (const float m : {0.1f, 0.5f, 0.9f}) {
    for (float h = -10.0f; h < 3200.0f; h += 0.05f) {
      EXPECT_LT(glm::length(continentsColour(h + 0.05f, 0.05f, m) - continentsColour(h, 0.05f, m)), 0.08f) << h;
    }
    for (float s = 0.0f; s < 0.6f; s += 0.002f) {
      EXPECT_LT(glm::length(continentsColour(600.0f, s + 0.002f, m) - continentsColour(600.0f, s, m)), 0.05f) << s;
    }
  }
}

// ---- Statistics of the world -----------------------------------------------------------------

struct WorldStats {
  double land = 0, snowOfLand = 0, steepOfLand = 0, sandOfLand = 0;
  double p10 = 0, p50 = 0, p90 = 0, p99 = 0, highest = 0, deepest = 0;
};

// 1000 km x 1000 km around the origin, one sample every `spacing` metres (2 km: 250 000), heights
// with their analytic slope. Steep: slope over 0.7 (35 degrees); snow: continentsSnow above 0.5.
WorldStats measure(std::uint32_t seed, bool erosion = false, double spacing = 2000.0) {
  TerrainParams params = continentsParams();
  params.erosion = erosion;
  const Terrain terrain(seed, params);
  std::vector<double> land;
  WorldStats w;
  int count = 0, snow = 0, steep = 0, sand = 0;
  const int side = static_cast<int>(1000000.0 / spacing);
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      const double x = -500000.0 + i * spacing + 0.37, z = -500000.0 + j * spacing + 0.61;
      const NoiseSample s = terrain.sample(x, z);
      ++count;
      w.deepest = std::min(w.deepest, s.value);
      if (s.value < 0.0) continue;
      land.push_back(s.value);
      const float moisture = static_cast<float>(terrain.moistureAt(x, z));
      steep += std::hypot(s.ddx, s.ddz) > 0.7;
      snow += continentsSnow(static_cast<float>(s.value), steepnessOf(s), moisture) > 0.5f;
      sand += s.value < 2.0;
    }
  }
  std::sort(land.begin(), land.end());
  const auto percentile = [&](double p) { return land[static_cast<std::size_t>(p * static_cast<double>(land.size() - 1))]; };
  const double n = static_cast<double>(land.size());
  w.land = n / count;
  w.snowOfLand = snow / n;
  w.steepOfLand = steep / n;
  w.sandOfLand = sand / n;
  w.p10 = percentile(0.1);
  w.p50 = percentile(0.5);
  w.p90 = percentile(0.9);
  w.p99 = percentile(0.99);
  w.highest = land.back();
  return w;
}

TEST(ContinentsStatistics, LandSeaRangesAndSnowInProportion) {
  // Measured (natively and under Node, the same numbers), seeds 1 / 42 / 2024:
  //   land 49.2 / 51.5 / 50.0 %, p10 117 / 119 / 125 m, p50 410 / 401 / 415 m,
  //   p90 1193 / 1222 / 1282 m, p99 2643 / 2671 / 2684 m, highest 3989 / 3936 / 3993 m,
  //   deepest -1533 / -1523 / -1504 m, snow 2.0 / 2.1 / 2.1 % of land, steep 2.7 / 3.0 / 3.1 %
  //   of land, beach (0-2 m) 0.15 / 0.13 / 0.13 % of land.
  // The ranges asserted: land 35-65 % (continents and sea in balance, not a water world or one
  // continent); half the land below 250-600 m (lowlands and hills), p99 in the mountains
  // (2000-3200 m), peaks 3000-4500 m; snow 1-8 % of land (the high peaks, not the ranges
  // entire); steep ground 1-8 % (cliffs and range flanks, not everywhere); the sea reaching
  // 1000 m deep.
  // The eroded world (--erosion on, the default) every 8 km (15 625 samples: point queries of the
  // eroded world cost more), the same bounds but two: its gullies' walls make more ground steep
  // (1-15 %), and steep ground holds no snow, so a little less lies (0.5-8 %; the colours' snow
  // that lingers in the gullies is not counted here). Measured, seeds 1 / 42 / 2024: land 49.1 /
  // 51.1 / 50.0 %, p50 403 / 397 / 408 m, p99 2457 / 2554 / 2572 m, highest 3517 / 3561 / 3868 m,
  // snow 1.0 / 0.9 / 1.1 % of land, steep 8.3 / 9.4 / 9.7 %.
  for (const bool erosion : {false, true}) {
    for (const std::uint32_t seed : {1u, 42u, 2024u}) {
      const WorldStats w = measure(seed, erosion, erosion ? 8000.0 : 2000.0);
      std::printf("seed %u%s: land %.1f %%, heights p10 %.0f p50 %.0f p90 %.0f p99 %.0f max %.0f m, deepest %.0f m, "
                  "snow %.1f %% of land, steep %.1f %%, beach (< 2 m) %.2f %%\n",
                  seed, erosion ? ", eroded" : "", 100 * w.land, w.p10, w.p50, w.p90, w.p99, w.highest, w.deepest,
                  100 * w.snowOfLand, 100 * w.steepOfLand, 100 * w.sandOfLand);
      EXPECT_GT(w.land, 0.35) << seed;
      EXPECT_LT(w.land, 0.65) << seed;
      EXPECT_GT(w.p50, 250.0) << seed;
      EXPECT_LT(w.p50, 600.0) << seed;
      EXPECT_GT(w.p99, 2000.0) << seed;
      EXPECT_LT(w.p99, 3200.0) << seed;
      EXPECT_GT(w.highest, 3000.0) << seed;
      EXPECT_LT(w.highest, 4500.0) << seed;
      EXPECT_LT(w.deepest, -1000.0) << seed;
      EXPECT_GT(w.snowOfLand, erosion ? 0.005 : 0.01) << seed;
      EXPECT_LT(w.snowOfLand, 0.08) << seed;
      EXPECT_GT(w.steepOfLand, 0.01) << seed;
      EXPECT_LT(w.steepOfLand, erosion ? 0.15 : 0.08) << seed;
    }
  }
}

}  // namespace
}  // namespace sky

namespace sky {
namespace {

// A flight in the continents starts over land, whatever the origin is: the nearest point of
// a spiral that is, and a point on land is its own answer.
TEST(Continents, TheStartIsTheNearestLand) {
  TerrainParams params;
  params.preset = TerrainPreset::Continents;
  for (const std::uint32_t seed : {1u, 42u, 2024u}) {
    const Terrain terrain(seed, params);
    const glm::dvec3 start = landNear(terrain, 0.0, 0.0);
    EXPECT_GE(start.y, 30.0) << "seed " << seed;
    EXPECT_LE(start.y, 600.0) << "seed " << seed;
    EXPECT_EQ(start.y, terrain.heightAt(start.x, start.z));
    EXPECT_LT(std::hypot(start.x, start.z), 100000.0);
    const glm::dvec3 again = landNear(terrain, start.x, start.z);
    EXPECT_EQ(again, start);
  }
  // Facing a way, the start looks at land: 1 to 8 km ahead is above the sea, for every heading.
  const Terrain world(1, params);
  for (int degrees = 0; degrees < 360; degrees += 45) {
    const double a = degrees * 3.14159265358979323846 / 180.0;
    const glm::dvec2 facing(std::cos(a), std::sin(a));
    const glm::dvec3 start = landNear(world, 0.0, 0.0, 30.0, 600.0, 500.0, 100000.0, facing);
    ASSERT_GE(start.y, 30.0) << degrees;
    for (const double ahead : {1000.0, 2000.0, 4000.0, 6000.0, 8000.0}) {
      EXPECT_GT(world.heightAt(start.x + ahead * facing.x, start.z + ahead * facing.y), 0.0) << degrees << " " << ahead;
    }
  }
  const Terrain classic(1);
  const glm::dvec3 none = landNear(classic, 0.0, 0.0, 1e6, 2e6, 500.0, 2000.0);  // no ground that high
  EXPECT_EQ(none.x, 0.0);
  EXPECT_EQ(none.z, 0.0);
}

}  // namespace
}  // namespace sky
