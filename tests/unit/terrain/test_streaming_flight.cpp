// A long flight at full boost through the real streamer and builder: with the page's slowest
// setting (one tile built per frame, no worker threads) the ground under and ahead of the
// plane is always there, and the live tile count stays bounded.
#include <gtest/gtest.h>

#include <memory>

#include <glm/geometric.hpp>

#include "core/terrain/tile_builder.h"
#include "core/terrain/tile_streamer.h"

namespace sky {
namespace {

TEST(StreamingFlight, NoHoleAheadAtFullBoostWithOneTilePerFrame) {
  auto terrain = std::make_shared<const Terrain>(42);
  const TerrainParams& p = terrain->params();
  TileStreamer streamer(p, StreamParams{8, 10});
  TileBuilder builder(terrain, 0);
  const double speed = 240.0, dt = 1.0 / 60.0;  // boost top speed, 60 fps
  const glm::dvec3 dir = glm::normalize(glm::dvec3(0.8, 0.0, -0.6));
  glm::dvec3 pos(-5000.0, 300.0, 7000.0);
  const double size = tileSize(p, 0);
  std::size_t maxLive = 0;
  int holes = 0;
  for (int frame = 0; frame < 60 * 120; ++frame) {  // two minutes, ~29 km
    pos += dir * speed * dt;
    streamer.update(pos, dir);
    streamer.takeEvictions();
    for (const TileKey& k : streamer.takeRequests(4 - std::min<std::size_t>(4, builder.queued()))) builder.submit(k);
    builder.buildOnCaller(0.0);  // exactly one tile this frame
    for (auto& mesh : builder.collect()) streamer.accept(mesh->key);
    maxLive = std::max(maxLive, streamer.liveCount());
    if (frame < 60 * 8) continue;  // the first seconds fill the whole circle
    // The tile under the plane and those up to 1.5 km ahead (the visible distance at this
    // speed before fog) must be ready.
    for (double ahead = 0.0; ahead <= 1500.0; ahead += size / 2) {
      const glm::dvec3 q = pos + dir * ahead;
      holes += !streamer.isReady(tileAt(p, q.x, q.z));
    }
  }
  EXPECT_EQ(holes, 0);
  EXPECT_LT(maxLive, 350u);
}

}  // namespace
}  // namespace sky
