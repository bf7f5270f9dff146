// A long flight at full boost through the real terrain pipeline (streamer, builder, upload
// budget), as the app drives it: with the page's slowest setting (no worker threads, 4 ms of
// building a frame, here a fixed four tiles: about the vertices a slow phone builds in it) the ground under and ahead of the plane is always there, the live tile
// count stays bounded, and what the render layer is told to hold matches what is live.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <glm/geometric.hpp>

#include "core/terrain/terrain_pipeline.h"

namespace sky {
namespace {

struct KeyLess {
  bool operator()(const TileKey& a, const TileKey& b) const {
    return a.level != b.level ? a.level < b.level : a.x != b.x ? a.x < b.x : a.z < b.z;
  }
};

TEST(StreamingFlight, NoHoleAheadAtFullBoostWithOneTilePerFrame) {
  const TerrainParams params;
  const ViewRange range = viewRangeFor(params, 2048.0);
  TerrainPipeline pipeline(42, range, 0, params);
  TerrainBudget budget;
  budget.buildSecondsPerFrame = 0.0;  // exactly buildTilesPerFrame, however fast the machine
  budget.buildTilesPerFrame = 4;
  const double speed = 240.0, dt = 1.0 / 60.0;  // boost top speed, 60 fps
  const glm::dvec3 dir = glm::normalize(glm::dvec3(0.8, 0.0, -0.6));
  glm::dvec3 pos(-5000.0, 300.0, 7000.0);
  std::set<TileKey, KeyLess> held;  // what a render layer applying the changes holds
  std::size_t maxLive = 0;
  int holes = 0;
  for (int frame = 0; frame < 60 * 120; ++frame) {  // two minutes, ~29 km
    pos += dir * speed * dt;
    TerrainChanges changes = pipeline.update(pos, dir, budget);
    if (changes.dropAll) held.clear();
    for (const TileKey& k : changes.evictions) ASSERT_EQ(held.erase(k), 1u) << "evicted a tile it never uploaded";
    for (const auto& mesh : changes.uploads) ASSERT_TRUE(held.insert(mesh->key).second) << "uploaded twice";
    ASSERT_EQ(held.size(), pipeline.liveTiles());
    maxLive = std::max(maxLive, pipeline.liveTiles());
    if (frame < 60 * 8) continue;  // the first seconds fill the whole circle
    // The tile under the plane and those up to 1.5 km ahead (the visible distance at this
    // speed before fog) must be ready.
    holes += pipeline.missingAhead(pos, dir, 1500.0);
  }
  EXPECT_EQ(holes, 0);
  const double unloadTiles = range.unloadMetres / tileSize(params, 0) + 0.5;
  EXPECT_LT(maxLive, static_cast<std::size_t>(3.1416 * unloadTiles * unloadTiles));  // the unload circle
}

TEST(StreamingFlight, DrawListHoldsOnlyReadyTilesInView) {
  const TerrainParams params;
  TerrainPipeline pipeline(7, viewRangeFor(params, 1024.0), 0, params);
  TerrainBudget budget;
  budget.uploadsPerFrame = 1000;
  const glm::dvec3 pos(100.0, 100.0, 100.0), dir(1.0, 0.0, 0.0);
  for (int frame = 0; frame < 400 && (frame == 0 || pipeline.pendingTiles() > 0); ++frame) {
    (void)pipeline.update(pos, dir, budget);  // no render layer here: only the lists are judged
  }
  ASSERT_EQ(pipeline.pendingTiles(), 0u);
  Camera camera;
  camera.position = pos;
  camera.lookAlong(dir, {0.0, 1.0, 0.0});
  camera.farPlane = 2000.0f;
  std::vector<TileKey> list;
  for (const DrawPatch& p : pipeline.drawList(camera).patches) {
    list.push_back(p.key);
    EXPECT_GT(p.morphStart, 1e20f) << "without the level of detail nothing morphs";
  }
  EXPECT_LT(list.size(), pipeline.liveTiles());  // the tiles behind are culled
  for (const TileKey& k : list) {
    EXPECT_GT(tileOrigin(params, k).x + tileSize(params, 0), pos.x - 1.0) << "a tile behind the camera";
  }
  // The tiles straight ahead, past where the view's lower edge meets the ground, are drawn.
  for (double ahead : {300.0, 700.0}) {
    const TileKey k = tileAt(params, pos.x + ahead, pos.z);
    EXPECT_NE(std::find(list.begin(), list.end(), k), list.end()) << ahead << " m ahead is not drawn";
  }
}

// The page without worker threads on a slow renderer: a frame's budget of as many tiles as it
// allows fills the far view's first picture in a few frames (the build queue follows the budget),
// where the old fixed queue of 48 tiles a frame took many.
TEST(StreamingFlight, TimeSlicedBuildingFillsTheFarViewInAFewFramesWhenTheBudgetAllows) {
  const TerrainParams params;
  const ViewRange range = viewRangeFor(params, 30000.0, 0.0, 0.0, true);
  const glm::dvec3 pos(0.0, 400.0, 0.0), dir(1.0, 0.0, 0.0);
  Camera camera;
  camera.position = pos;
  camera.lookAlong(dir, {0.0, 1.0, 0.0});
  camera.farPlane = static_cast<float>(range.farPlane);
  const auto framesToFill = [&](int tilesPerFrame) {
    TerrainPipeline pipeline(5, range, 0, params);
    TerrainBudget budget;
    budget.buildSecondsPerFrame = 0.0;  // exactly buildTilesPerFrame, however fast the machine
    budget.buildTilesPerFrame = tilesPerFrame;
    budget.uploadsPerFrame = 1 << 20;
    for (int frame = 1; frame <= 200; ++frame) {
      (void)pipeline.update(pos, dir, budget);
      if (pipeline.drawList(camera).complete) return frame;
    }
    return 1000;
  };
  const int slow = framesToFill(48), fast = framesToFill(2000);
  EXPECT_LE(fast, 4) << "frames to fill the view with 2000 tiles a frame";
  EXPECT_GT(slow, 2 * fast) << "with 48 tiles a frame it took " << slow;
}

TEST(StreamingFlight, TheBudgetFollowsSlowFramesFillingMoreUntilTheViewIsWhole) {
  const TerrainBudget idle;
  const TerrainBudget filling = terrainBudgetAfter(0.5, true), flying = terrainBudgetAfter(0.5, false);
  EXPECT_DOUBLE_EQ(filling.buildSecondsPerFrame, 0.25);  // as long again, at most a quarter of a second
  EXPECT_DOUBLE_EQ(flying.buildSecondsPerFrame, 0.1);    // a fifth
  EXPECT_GT(filling.uploadsPerFrame, 100000);
  EXPECT_TRUE(filling.filling);
  EXPECT_FALSE(flying.filling);
  EXPECT_EQ(flying.uploadsPerFrame, idle.uploadsPerFrame);
  EXPECT_DOUBLE_EQ(terrainBudgetAfter(1.0 / 60.0, false).buildSecondsPerFrame, idle.buildSecondsPerFrame);  // fast frames: 4 ms
  EXPECT_DOUBLE_EQ(terrainBudgetAfter(std::nan(""), true).buildSecondsPerFrame, idle.buildSecondsPerFrame);
  EXPECT_DOUBLE_EQ(terrainBudgetAfter(-1.0, true).buildSecondsPerFrame, idle.buildSecondsPerFrame);
}

TEST(StreamingFlight, DistanceLoopsAreBoundedWhateverTheInput) {
  const TerrainParams params;
  const double nan = std::nan("");
  for (const ViewRange& raw : {ViewRange{1e30, 1e30, 0, 1e30, 1e30}, ViewRange{nan, nan, nan, nan, nan},
                               ViewRange{-5, -5, 0, 0, 0}}) {
    TerrainPipeline pipeline(3, raw, 0, params);
    (void)pipeline.update({0.0, 100.0, 0.0}, {1.0, 0.0, 0.0}, TerrainBudget{});
    const double tiles = viewRangeFor(params, kMaxViewMetres).unloadMetres / tileSize(params, 0) + 0.5;
    EXPECT_LE(pipeline.pendingTiles(), static_cast<std::size_t>(3.1416 * tiles * tiles));  // the largest view's circle
    EXPECT_GT(pipeline.missingAhead({0.0, 100.0, 0.0}, {1.0, 0.0, 0.0}, 1e30), 0);  // returns at all
  }
}

}  // namespace
}  // namespace sky

namespace sky {
namespace {

// With the level of detail: the quadtree's nodes load coarse first, the draw list then holds
// the selection's patches with their morph ranges, and a long hop frees what is left behind.
TEST(StreamingFlight, TheLevelOfDetailLoadsCoarseFirstAndFreesWhatItLeaves) {
  const TerrainParams params;
  TerrainPipeline pipeline(7, viewRangeFor(params, 10000.0, 0.0, 0.0, true), 0, params);
  TerrainBudget budget;
  budget.buildSecondsPerFrame = 0.0;  // one tile per frame
  budget.uploadsPerFrame = 1000;
  const glm::dvec3 dir(1.0, 0.0, 0.0);
  glm::dvec3 pos(100.0, 600.0, 100.0);
  Camera camera;
  camera.lookAlong(dir, {0.0, 1.0, 0.0});
  camera.farPlane = 11000.0f;
  int firstLevel = -1;
  std::size_t frames = 0;
  for (; frames < 3000 && (frames == 0 || pipeline.pendingTiles() > 0); ++frames) {
    const TerrainChanges c = pipeline.update(pos, dir, budget);
    if (firstLevel < 0 && !c.uploads.empty()) firstLevel = c.uploads.front()->key.level;
  }
  ASSERT_EQ(pipeline.pendingTiles(), 0u);
  EXPECT_EQ(firstLevel, lodTopLevel(LodParams{}, 10000.0)) << "the far view comes first";
  camera.position = pos;
  const TerrainDrawList list = pipeline.drawList(camera);
  ASSERT_FALSE(list.patches.empty());
  int finer = 0;
  for (const DrawPatch& p : list.patches) {
    EXPECT_TRUE(pipeline.isReady(p.key));
    EXPECT_LE(p.morphEnd, lodRange(LodParams{}, p.key.level));
    finer += p.key.level == 0;
  }
  EXPECT_GT(finer, 0) << "level 0 is drawn near the eye";
  EXPECT_EQ(pipeline.missingAhead(pos, dir, 8000.0), 0);
  const std::size_t live = pipeline.liveTiles();
  pos.x += 200000.0;
  std::size_t evicted = 0;
  for (int f = 0; f < 3; ++f) evicted += pipeline.update(pos, dir, budget).evictions.size();
  EXPECT_EQ(evicted, live) << "nothing near the old place is wanted any more";
}

}  // namespace
}  // namespace sky
