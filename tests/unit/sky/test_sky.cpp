// Time of day: the sun's path and colours, and the JSON stats writer.
#include <gtest/gtest.h>

#include "core/sky/sky_model.h"
#include "core/report/stats.h"

namespace sky {
namespace {

TEST(Sky, SunRisesInTheEastPeaksAtNoonAndSetsInTheWest) {
  EXPECT_NEAR(skyAt(6.0).sunDirection.y, 0.0f, 1e-5f);
  EXPECT_GT(skyAt(6.0).sunDirection.x, 0.9f);   // east
  EXPECT_LT(skyAt(18.0).sunDirection.x, -0.9f);  // west
  EXPECT_GT(skyAt(12.0).sunDirection.y, skyAt(9.0).sunDirection.y);
  EXPECT_LT(skyAt(0.0).sunDirection.y, 0.0f);    // night
}

TEST(Sky, LowSunIsWarmNoonIsNeutralNightIsDark) {
  const SkyState noon = skyAt(12.0), evening = skyAt(17.6), night = skyAt(1.0);
  EXPECT_GT(evening.sunColour.r / evening.sunColour.b, 1.8f);
  EXPECT_LT(noon.sunColour.r / noon.sunColour.b, 1.2f);
  EXPECT_LT(night.sunColour.r + night.sunColour.g + night.sunColour.b, 0.05f);
  EXPECT_GT(noon.horizonColour.b, noon.horizonColour.r);  // blue sky by day
}

TEST(Stats, JsonObjectEscapesAndFormats) {
  JsonObject o;
  o.add("frames", 3).add("name", "a\"b\\c\n").add("ok", true).add("x", 0.5).addArray("p", {1.0, -2.5});
  EXPECT_EQ(o.str(), R"({"frames":3,"name":"a\"b\\c\n","ok":true,"x":0.5,"p":[1,-2.5]})");
}

TEST(Stats, FrameTimerMeanWorstAndHistory) {
  FrameTimer t;
  t.record(0.010);
  t.record(0.030);
  EXPECT_EQ(t.frames(), 2);
  EXPECT_NEAR(t.meanMs(), 20.0, 1e-9);
  EXPECT_NEAR(t.worstMs(), 30.0, 1e-9);
  const auto h = t.historyMs();
  EXPECT_NEAR(h[FrameTimer::kHistory - 1], 30.0f, 1e-4f);
  EXPECT_NEAR(h[FrameTimer::kHistory - 2], 10.0f, 1e-4f);
}

}  // namespace
}  // namespace sky
