// Time of day: the sun's path and colours.
#include <gtest/gtest.h>

#include "core/sky/sky_model.h"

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

}  // namespace
}  // namespace sky
