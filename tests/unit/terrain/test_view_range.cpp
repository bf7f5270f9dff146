// One view-range policy in metres: the streamer's distances, the fog and the far plane.
#include <gtest/gtest.h>

#include <cmath>

#include "core/terrain/view_range.h"

namespace sky {
namespace {

TEST(ViewRange, FollowsTheViewDistance) {
  const TerrainParams p;
  const ViewRange r = viewRangeFor(p, 2048.0);
  EXPECT_EQ(r.loadMetres, 2048.0);
  EXPECT_EQ(r.unloadMetres, 2048.0 + 2 * tileSize(p, 0));
  EXPECT_LT(r.fogEnd, r.loadMetres);  // the loaded edge is never seen
  EXPECT_LT(r.fogStart, r.fogEnd);
  EXPECT_GT(r.farPlane, r.loadMetres);
  // --air scattering: the world's edge blends into the sky over the view's last stretch only.
  EXPECT_LT(r.edgeEnd, r.loadMetres);
  EXPECT_LT(r.edgeStart, r.edgeEnd);
  EXPECT_GE(r.edgeStart, 0.5 * r.loadMetres);
}

TEST(ViewRange, FogSettingsWinAndStartStaysBeforeTheEnd) {
  const ViewRange r = viewRangeFor(TerrainParams{}, 2048.0, 900.0, 600.0);
  EXPECT_EQ(r.fogEnd, 600.0);
  EXPECT_LT(r.fogStart, r.fogEnd);
}

TEST(ViewRange, ClampsWhatTheStreamerCannotServe) {
  EXPECT_EQ(viewRangeFor(TerrainParams{}, 1e30).loadMetres, kMaxViewMetres);
  EXPECT_EQ(viewRangeFor(TerrainParams{}, -5.0).loadMetres, kMinViewMetres);
  EXPECT_EQ(viewRangeFor(TerrainParams{}, std::nan("")).loadMetres, kMinViewMetres);
}

}  // namespace
}  // namespace sky
