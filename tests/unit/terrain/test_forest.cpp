// The forests (core/terrain/forest.h): a golden hash of the placement (the same natively and in
// WebAssembly), the tiles' trees the same as a flight's point queries find, density following
// moisture, slope and altitude (none on sand, rock, snow, steep ground or under the sea), and the
// trees' shapes as collisions see them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "core/flight/flight_model.h"
#include "core/terrain/forest.h"
#include "core/terrain/terrain.h"
#include "core/terrain/terrain_pipeline.h"
#include "core/terrain/view_range.h"
#include "core/math/fnv.h"

namespace sky {
namespace {

TerrainParams forestParams(bool erosion = true) {
  TerrainParams p;
  p.preset = TerrainPreset::Continents;
  p.erosion = erosion;
  p.trees = true;
  return p;
}

double terrainAt(const TerrainPipeline& p, const glm::dvec3& eye) { return std::max(p.terrain().heightAt(eye.x, eye.z), 0.0); }

TileMesh planted(const Terrain& t, const TileKey& key) {
  TileMesh m;
  TileScratch s;
  t.buildTile(key, m, s);
  plantTrees(t.seed(), t.params(), m);
  return m;
}

// A dense forest at 200 m in seed 1's world, 7 km west of the start: 240 of a tile's 256 cells.
constexpr double kForestX = -7100.0, kForestZ = 2100.0;

TEST(Forest, GoldenHashIsIdenticalOnEveryTarget) {
  // The trees of 3 x 3 tiles of the forest, eroded: every field of every tree, bit for bit.
  const Terrain terrain(1, forestParams());
  const TileKey corner = tileAt(terrain.params(), kForestX, kForestZ);
  std::uint64_t h = 1469598103934665603ull;
  std::size_t trees = 0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const TileMesh m = planted(terrain, {0, corner.x + c, corner.z + r});
      trees += m.trees.size();
      h = fnv(h, m.trees.data(), m.trees.size() * sizeof(Tree));
    }
  }
  EXPECT_GT(trees, 9u * 180u) << "a dense forest";
  std::printf("forest golden hash 0x%016llx over %zu trees\n", static_cast<unsigned long long>(h), trees);
  EXPECT_EQ(h, 0x4f0b34ebe6489ec5ull);
}

TEST(Forest, TilesHoldTheTreesAFlightFinds) {
  // What a flight collides with (Forest: point queries of the height function) is what the tiles
  // draw: the same cells hold trees, at the same places, of the same kind and size, at the same
  // height; in the eroded world and the plain one, and in classic's hills.
  struct Case {
    TerrainParams params;
    double x, z;
  };
  TerrainParams classic;
  classic.trees = true;
  for (const Case& k : {Case{forestParams(true), kForestX, kForestZ}, Case{forestParams(false), kForestX, kForestZ},
                        Case{classic, 0.0, 0.0}}) {
    const auto terrain = std::make_shared<const Terrain>(1, k.params);
    const Forest forest(terrain);
    // The first tile eastwards with woods (classic's grass band is patchy).
    TileKey key = tileAt(terrain->params(), k.x, k.z);
    TileMesh m = planted(*terrain, key);
    for (int step = 0; step < 200 && m.trees.size() < 40; ++step) m = planted(*terrain, key = {0, key.x + 1, key.z});
    const std::int64_t perTile = terrain->params().cellsPerTile / 2;
    std::size_t found = 0;
    for (std::int64_t j = 0; j < perTile; ++j) {
      for (std::int64_t i = 0; i < perTile; ++i) {
        WorldTree w;
        if (!forest.treeOfCell(key.x * perTile + i, key.z * perTile + j, w)) continue;
        ASSERT_LT(found, m.trees.size()) << "the flight finds more trees than the tile has";
        const Tree& t = m.trees[found++];
        // The tile keeps its trees in floats from its origin.
        EXPECT_NEAR(m.origin.x + t.x, w.foot.x, 1e-4);
        EXPECT_NEAR(m.origin.z + t.z, w.foot.z, 1e-4);
        EXPECT_EQ(t.base, w.tree.base);
        EXPECT_EQ(t.height, w.tree.height);
        EXPECT_EQ(t.radius, w.tree.radius);
        EXPECT_EQ(t.kind, w.tree.kind);
      }
    }
    EXPECT_EQ(found, m.trees.size());
    EXPECT_GT(found, 20u) << terrainPresetName(k.params.preset) << " has woods here";
  }
}

TEST(Forest, AForestAloneIsItsFinestTilesTrees) {
  // The far trees (Terrain::plantForest: a finest tile's cells' centres alone) are the finest
  // tile's, bit for bit but for the coarser level's ground (the finest patches morph to it), in
  // the eroded world, the plain one and classic's hills.
  TerrainParams classic;
  classic.trees = true;
  for (const TerrainParams& params : {forestParams(true), forestParams(false), classic}) {
    const Terrain terrain(1, params);
    const double x = params.preset == TerrainPreset::Classic ? 900.0 : kForestX;
    std::size_t trees = 0;
    TileScratch scratch;
    for (int k = 0; k < 6; ++k) {
      const TileKey key = tileAt(params, x + k * 128.0, kForestZ - k * 256.0);
      const TileMesh tile = planted(terrain, key);
      TileMesh forest;
      terrain.plantForest({kForestLevel, key.x, key.z}, forest, scratch);
      EXPECT_EQ(forest.key.level, kForestLevel);
      EXPECT_TRUE(forest.vertices.empty());
      EXPECT_EQ(forest.origin, tile.origin);
      ASSERT_EQ(forest.trees.size(), tile.trees.size()) << terrainPresetName(params.preset) << ", tile " << k;
      for (std::size_t i = 0; i < tile.trees.size(); ++i) {
        Tree a = tile.trees[i], b = forest.trees[i];
        EXPECT_EQ(b.coarseBase, b.base);
        a.coarseBase = b.coarseBase = 0.0f;
        EXPECT_EQ(0, std::memcmp(&a, &b, sizeof(Tree))) << "tree " << i;
        EXPECT_GE(b.base, forest.minHeight);
        EXPECT_LE(b.base + b.height, forest.maxHeight);
      }
      trees += tile.trees.size();
    }
    EXPECT_GT(trees, 100u) << terrainPresetName(params.preset);
  }
}

TEST(Forest, ThePipelineStreamsTheForestsBeyondTheFinestPatches) {
  // With trees and a reach, the pipeline keeps the forests' tiles from half the finest level's
  // range to the reach (as the level of detail measures distance), and frees them as the eye
  // moves on or the reach goes; the terrain's own tiles are not counted with them.
  TerrainParams params = forestParams();
  ViewRange range = viewRangeFor(params, 4096.0, 0.0, 0.0, true);
  TerrainPipeline pipeline(1, range, 0, params);
  pipeline.setForestReach(2000.0);
  const glm::dvec3 eye(kForestX, 300.0, kForestZ);
  TerrainBudget budget;
  budget.buildSecondsPerFrame = 0.0;
  budget.buildTilesPerFrame = 400;
  std::size_t forests = 0, terrain = 0;
  for (int frame = 0; frame < 400 && (frame < 2 || pipeline.pendingTiles() > 0); ++frame) {
    TerrainChanges changes = pipeline.update(eye, glm::dvec3(1, 0, 0), budget);
    for (const auto& m : changes.uploads) (m->key.level == kForestLevel ? forests : terrain) += 1;
    for (const auto& m : changes.uploads) {
      if (m->key.level != kForestLevel) continue;
      const double d = lodDistance(params, {0, m->key.x, m->key.z}, eye, 300.0 - terrainAt(pipeline, eye));
      EXPECT_GE(d, 512.0);
      EXPECT_LE(d, 2000.0);
    }
  }
  EXPECT_EQ(pipeline.pendingTiles(), 0u);
  EXPECT_EQ(pipeline.forestTiles(), forests);
  EXPECT_GT(forests, 300u) << "a ring from 0.5 to 2 km of 128 m tiles";
  EXPECT_LT(forests, 800u);
  EXPECT_EQ(pipeline.liveTiles(), terrain) << "the forests are not terrain tiles";
  // Away: the old ring goes, a new one comes, as many.
  std::size_t evicted = 0;
  for (int frame = 0; frame < 400 && (frame < 2 || pipeline.pendingTiles() > 0); ++frame) {
    TerrainChanges changes = pipeline.update(eye + glm::dvec3(20000.0, 0.0, 0.0), glm::dvec3(1, 0, 0), budget);
    for (const TileKey& k : changes.evictions) evicted += k.level == kForestLevel;
  }
  EXPECT_EQ(evicted, forests);
  EXPECT_NEAR(static_cast<double>(pipeline.forestTiles()), static_cast<double>(forests), 0.2 * forests);
  pipeline.setForestReach(0.0);
  evicted = 0;
  TerrainChanges changes = pipeline.update(eye + glm::dvec3(20000.0, 0.0, 0.0), glm::dvec3(1, 0, 0), budget);
  for (const TileKey& k : changes.evictions) evicted += k.level == kForestLevel;
  EXPECT_GT(evicted, 0u);
  EXPECT_EQ(pipeline.forestTiles(), 0u);
}

TEST(Forest, DensityFollowsMoistureSlopeAndAltitude) {
  const auto d = [](float h, float steep, float m) { return forestDensity(TerrainPreset::Continents, h, steep, m); };
  EXPECT_GT(d(300.0f, 0.0f, 0.9f), 0.85f) << "wet lowland: forest";
  EXPECT_GT(d(300.0f, 0.0f, 0.9f), d(300.0f, 0.0f, 0.6f)) << "thinner where drier";
  EXPECT_GT(d(300.0f, 0.0f, 0.6f), d(300.0f, 0.0f, 0.5f));
  EXPECT_EQ(d(300.0f, 0.0f, 0.3f), 0.0f) << "dry grassland";
  EXPECT_EQ(d(-5.0f, 0.0f, 0.9f), 0.0f) << "under the sea";
  EXPECT_EQ(d(2.5f, 0.0f, 0.9f), 0.0f) << "the beach";
  EXPECT_EQ(d(300.0f, 0.2f, 0.9f), 0.0f) << "a slope of 37 degrees";
  EXPECT_EQ(d(1900.0f, 0.0f, 0.9f), 0.0f) << "above the tree line";
  EXPECT_LT(d(1600.0f, 0.0f, 0.9f), d(1000.0f, 0.0f, 0.9f)) << "thinning towards it";
  EXPECT_EQ(d(2600.0f, 0.0f, 0.9f), 0.0f) << "rock and snow";
  EXPECT_EQ(forestDensity(TerrainPreset::Classic, 40.0f, 0.0f, 0.5f), 0.0f) << "classic's rock band";
  EXPECT_GT(forestDensity(TerrainPreset::Classic, 12.0f, 0.0f, 0.5f), 0.9f) << "classic's grass";
}

TEST(Forest, TreesStandOnlyWhereTheGroundHoldsThem) {
  // Every tree of a strip of tiles across coast, lowland and range: its cell's centre is land above
  // the beach, below the tree line, not steep; and the forest's own tiles are full.
  const Terrain terrain(1, forestParams());
  const int cells = terrain.params().cellsPerTile;
  int trees = 0, bare = 0;
  for (int k = 0; k < 40; ++k) {
    const TileKey key = tileAt(terrain.params(), kForestX + k * 1500.0, kForestZ - k * 9000.0);
    const TileMesh m = planted(terrain, key);
    trees += static_cast<int>(m.trees.size());
    bare += m.trees.empty();
    for (const Tree& t : m.trees) {
      const int c = static_cast<int>(t.x / terrain.params().cellSize) | 1, r = static_cast<int>(t.z / terrain.params().cellSize) | 1;
      const TerrainVertex& v = m.vertices[static_cast<std::size_t>(r) * (cells + 1) + c];
      EXPECT_GT(v.py, 3.0f);
      EXPECT_LT(v.py, 1800.0f);
      EXPECT_LT(1.0f - v.ny, 0.16f);
      EXPECT_GT(v.a, 100) << "wet enough";
      EXPECT_GT(t.height, 2.0f);
      EXPECT_LE(t.height, forest::kTallest);
      EXPECT_LE(t.radius, forest::kWidest * forestCell(terrain.params()));
      EXPECT_NEAR(t.base, v.py, 4.0f) << "on the ground";
    }
  }
  EXPECT_GT(trees, 1000);
  EXPECT_GT(bare, 5) << "some of the strip is sea, range or dry";
}

TEST(Forest, FlyingThreeMetresOverTheForestIsACrashIntoATree) {
  // A level flight 3 m above the ground of the forest, along the flattest way towards a tree's
  // trunk: it crashes into a tree, and stops there; without the trees the same flight goes on.
  const auto terrain = std::make_shared<const Terrain>(1, forestParams());
  const auto forest = std::make_shared<const Forest>(terrain);
  const GroundQuery ground = [terrain](double x, double z) { return terrain->heightAt(x, z); };
  std::vector<WorldTree> near;
  forest->treesNear(kForestX, kForestZ, 30.0, near);
  ASSERT_FALSE(near.empty());
  // The start: 40 m from the first tree, on the side where the ground between is the flattest.
  const WorldTree target = near.front();
  double best = 1e9, heading = 0.0;
  for (int k = 0; k < 24; ++k) {
    const double a = k * 2.0 * 3.14159265358979 / 24;
    const glm::dvec3 dir(std::cos(a), 0.0, std::sin(a));
    double lowest = 1e9, highest = -1e9;
    for (int i = 0; i <= 40; ++i) {
      const glm::dvec3 p = target.foot - dir * (40.0 - i);
      const double h = ground(p.x, p.z);
      lowest = std::min(lowest, h), highest = std::max(highest, h);
    }
    if (highest - lowest < best) best = highest - lowest, heading = a;
  }
  ASSERT_LT(best, 2.0) << "a way over flat enough ground";
  const glm::dvec3 dir(std::cos(heading), 0.0, std::sin(heading));
  const glm::dvec3 from = target.foot - dir * 40.0;
  for (const bool trees : {true, false}) {
    FlightParams params;
    params.cruiseSpeed = 40.0;
    FlightModel model(params);
    if (trees) model.setObstacles({[forest](const glm::dvec3& p, double m) { return forest->hit(p, m); }, forest::kTallest});
    model.reset(glm::dvec3(from.x, ground(from.x, from.z) + 3.0, from.z), heading);
    for (int i = 0; i < 120 && !model.crashed(); ++i) model.step({}, 1.0 / 120.0, ground);  // 1 s: 40 m
    if (trees) {
      ASSERT_TRUE(model.crashed());
      EXPECT_EQ(model.state().crashCause, CrashCause::Tree);
      EXPECT_GT(model.state().position.y, ground(model.state().position.x, model.state().position.z) + 2.0) << "caught in it";
    } else {
      EXPECT_FALSE(model.crashed()) << crashCauseName(model.state().crashCause);
    }
  }
}

TEST(Forest, ShapesAreTrunksAndCrowns) {
  Tree conifer;
  conifer.kind = TreeKind::Conifer;
  conifer.height = 20.0f;
  conifer.radius = 4.0f;
  EXPECT_TRUE(treeContains(conifer, {0.0, 1.0, 0.0}, 0.0)) << "the trunk";
  EXPECT_FALSE(treeContains(conifer, {2.0, 1.0, 0.0}, 0.0)) << "beside the trunk, under the crown";
  EXPECT_TRUE(treeContains(conifer, {3.5, 3.0, 0.0}, 0.0)) << "the crown's foot";
  EXPECT_FALSE(treeContains(conifer, {3.5, 15.0, 0.0}, 0.0)) << "beside the narrow top";
  EXPECT_TRUE(treeContains(conifer, {0.5, 19.0, 0.0}, 0.0)) << "the top";
  EXPECT_FALSE(treeContains(conifer, {0.0, 21.0, 0.0}, 0.0)) << "above it";
  EXPECT_TRUE(treeContains(conifer, {0.0, 21.0, 0.0}, 1.5)) << "above it, within the margin";
  Tree broadleaf = conifer;
  broadleaf.kind = TreeKind::Broadleaf;
  broadleaf.radius = 6.0f;
  EXPECT_TRUE(treeContains(broadleaf, {5.5, 12.4, 0.0}, 0.0)) << "the crown's widest";
  EXPECT_FALSE(treeContains(broadleaf, {5.5, 5.0, 0.0}, 0.0)) << "under it";
  EXPECT_FALSE(treeContains(broadleaf, {0.0, 19.5, 0.0}, 0.0)) << "over it";
  EXPECT_TRUE(treeContains(broadleaf, {0.0, 2.0, 0.0}, 0.0)) << "its trunk";
}

}  // namespace
}  // namespace sky
