// Tile keys, streaming around a moving viewer, and building on workers or the caller.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <set>
#include <thread>

#include "core/terrain/tile_builder.h"
#include "core/terrain/tile_streamer.h"

namespace sky {
namespace {

// Load and unload distances in tiles of the finest level.
ViewRange inTiles(double load, double unload) {
  ViewRange r;
  r.loadMetres = load * tileSize(TerrainParams{}, 0);
  r.unloadMetres = unload * tileSize(TerrainParams{}, 0);
  return r;
}

TEST(TileKeys, TileAtFloorsNegativesToo) {
  const TerrainParams p;
  const double size = tileSize(p, 0);
  EXPECT_EQ(tileAt(p, 0.0, 0.0).x, 0);
  EXPECT_EQ(tileAt(p, -0.001, 0.0).x, -1);
  EXPECT_EQ(tileAt(p, -size, 0.0).x, -1);
  EXPECT_EQ(tileAt(p, -size - 0.5, 0.0).x, -2);
  EXPECT_EQ(tileAt(p, size * 3 + 1, -size * 2 - 1).z, -3);
  EXPECT_EQ(tileAt(p, 1e8, 1e8).x, static_cast<std::int64_t>(std::floor(1e8 / size)));
  // Levels double the size.
  EXPECT_DOUBLE_EQ(tileSize(p, 2), 4 * size);
  EXPECT_EQ(tileAt(p, -1.0, 0.0, 3).x, -1);
}

TEST(Streamer, LoadsWithinTheRadiusNearestFirst) {
  const TerrainParams p;
  TileStreamer s(p, inTiles(4, 6));
  const double half = tileSize(p, 0) / 2;
  s.update({half, 100.0, half}, {1.0, 0.0, 0.0});  // the centre of tile (0, 0), facing +x
  const std::vector<TileKey> order = s.takeRequests(100000);
  const auto rank = [&](TileKey k) { return std::find(order.begin(), order.end(), k) - order.begin(); };
  ASSERT_GE(order.size(), 9u);
  EXPECT_EQ(order[0], (TileKey{0, 0, 0}));  // the tile under the viewer comes first
  EXPECT_EQ(order[1], (TileKey{0, 1, 0}));  // then the one in front (+x)
  // The sides before the one behind, and near before far.
  EXPECT_LT(rank({0, 0, 1}), rank({0, -1, 0}));
  EXPECT_LT(rank({0, 0, -1}), rank({0, -1, 0}));
  EXPECT_LT(rank({0, -1, 0}), rank({0, -3, 0}));
  for (const TileKey& k : order) EXPECT_TRUE(s.accept(k, 0.0f, 0.0f));
  // Circle of radius 4 (+half a tile) around the centre.
  EXPECT_GT(s.liveCount(), 45u);
  EXPECT_LT(s.liveCount(), 81u);
}

TEST(Streamer, FreesBeyondTheUnloadRadiusAndStaysBoundedOverALongFlight) {
  const TerrainParams p;
  TileStreamer s(p, inTiles(8, 10));
  std::set<std::pair<std::int64_t, std::int64_t>> live;
  std::size_t maxLive = 0, evicted = 0;
  glm::dvec3 pos{0.0, 100.0, 0.0};
  for (int frame = 0; frame < 4000; ++frame) {  // ~200 km diagonal, in 50 m steps
    pos += glm::dvec3(40.0, 0.0, 30.0);
    s.update(pos, {0.8, 0.0, 0.6});
    for (const TileKey& k : s.takeRequests(100000)) {
      ASSERT_TRUE(s.accept(k, 0.0f, 0.0f));
      live.insert({k.x, k.z});
    }
    for (const TileKey& k : s.takeEvictions()) {
      ASSERT_EQ(live.erase({k.x, k.z}), 1u);  // only live tiles are evicted, once
      ++evicted;
    }
    ASSERT_EQ(live.size(), s.liveCount());
    maxLive = std::max(maxLive, s.liveCount());
  }
  EXPECT_GT(evicted, 10000u);
  // Bounded by the unload circle (radius 10 tiles): pi * 10.5^2 ~ 346.
  EXPECT_LT(maxLive, 350u);
  const TileKey centre = tileAt(p, pos.x, pos.z);
  for (const auto& [x, z] : live) {
    const double dx = static_cast<double>(x - centre.x), dz = static_cast<double>(z - centre.z);
    EXPECT_LE(std::sqrt(dx * dx + dz * dz), 11.5);
  }
}

TEST(Streamer, TilesThatLeftWhileBuildingAreDropped) {
  const TerrainParams p;
  TileStreamer s(p, inTiles(2, 3));
  s.update({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  const std::vector<TileKey> requested = s.takeRequests(100);
  s.update({1e6, 0.0, 0.0}, {1.0, 0.0, 0.0});  // teleported far away meanwhile
  for (const TileKey& k : requested) EXPECT_FALSE(s.accept(k, 0.0f, 0.0f));
  EXPECT_EQ(s.liveCount(), 0u);
  EXPECT_EQ(s.inFlightCount(), 0u);
  EXPECT_TRUE(s.takeEvictions().empty());  // nothing had been uploaded
}

TEST(Builder, WorkersAndCallerBuildIdenticalTiles) {
  auto terrain = std::make_shared<const Terrain>(9);
  std::vector<TileKey> keys = {{0, 0, 0}, {0, -1, 2}, {0, 5, -5}};
  TileBuilder onCaller(terrain, 0);
  for (const TileKey& k : keys) onCaller.submit(k);
  while (onCaller.queued() > 0) onCaller.buildOnCaller(1.0);
  auto a = onCaller.collect();
  ASSERT_EQ(a.size(), keys.size());
  if (!SKYSCAPE_HAS_THREADS) GTEST_SKIP() << "this runtime has no threads (WebAssembly without pthreads)";
  TileBuilder pool(terrain, 2);
  for (const TileKey& k : keys) pool.submit(k);
  std::vector<std::unique_ptr<TileMesh>> b;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (b.size() < keys.size() && std::chrono::steady_clock::now() < deadline) {
    for (auto& m : pool.collect()) b.push_back(std::move(m));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(b.size(), keys.size());
  for (const auto& ma : a) {
    for (const auto& mb : b) {
      if (ma->key != mb->key) continue;
      ASSERT_EQ(ma->vertices.size(), mb->vertices.size());
      EXPECT_EQ(0, std::memcmp(ma->vertices.data(), mb->vertices.data(), ma->vertices.size() * sizeof(TerrainVertex)));
    }
  }
}

TEST(Builder, CallerBuildingRespectsTheBudget) {
  auto terrain = std::make_shared<const Terrain>(9);
  TileBuilder b(terrain, 0);
  for (int i = 0; i < 50; ++i) b.submit({0, i, 0});
  // A zero budget still makes progress: exactly one tile per call.
  EXPECT_EQ(b.buildOnCaller(0.0), 1);
  EXPECT_EQ(b.queued(), 49u);
  EXPECT_EQ(b.collect().size(), 1u);
}

}  // namespace
}  // namespace sky
