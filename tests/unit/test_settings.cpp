// The one settings parser: desktop flags (strict) and URL parameters (lenient).
#include <gtest/gtest.h>

#include "core/settings.h"

namespace sky {
namespace {

TEST(Settings, ParsesEveryFormOfFlag) {
  const ParsedSettings p = parseSettings({"--seed", "42", "--width=800", "--height", "600", "--frames", "10",
                                          "--pos", "1.5,-2,1e8", "--heading", "90", "--time", "18.5",
                                          "--msaa", "off", "--view", "6", "--dt", "0.016"},
                                         ParseMode::Strict);
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.settings.seed, 42u);
  EXPECT_EQ(p.settings.width, 800);
  EXPECT_EQ(p.settings.height, 600);
  EXPECT_EQ(p.settings.frames, 10);
  ASSERT_TRUE(p.settings.startPosition.has_value());
  EXPECT_EQ(p.settings.startPosition->z, 1e8);
  EXPECT_EQ(p.settings.headingDegrees, 90.0);
  EXPECT_EQ(p.settings.timeOfDay, 18.5);
  EXPECT_FALSE(p.settings.msaa);
  EXPECT_EQ(p.settings.viewDistanceTiles, 6);
  EXPECT_DOUBLE_EQ(p.settings.fixedDt, 0.016);
}

TEST(Settings, StrictModeNamesTheBadFlag) {
  EXPECT_EQ(parseSettings({"--bogus"}, ParseMode::Strict).error, "unknown flag '--bogus'");
  EXPECT_NE(parseSettings({"--seed", "abc"}, ParseMode::Strict).error.find("--seed"), std::string::npos);
  EXPECT_NE(parseSettings({"--seed", "-1"}, ParseMode::Strict).error.find("--seed"), std::string::npos);
  EXPECT_NE(parseSettings({"--width"}, ParseMode::Strict).error.find("needs a value"), std::string::npos);
  EXPECT_NE(parseSettings({"--width", "10"}, ParseMode::Strict).error.find("64..16384"), std::string::npos);
  EXPECT_NE(parseSettings({"--pos", "1,2"}, ParseMode::Strict).error.find("X,Y,Z"), std::string::npos);
  EXPECT_NE(parseSettings({"--time", "nan"}, ParseMode::Strict).error.find("--time"), std::string::npos);
  EXPECT_NE(parseSettings({"stray"}, ParseMode::Strict).error.find("stray"), std::string::npos);
}

TEST(Settings, LenientModeWarnsAndKeepsDefaults) {
  const ParsedSettings p = parseSettings({"--seed", "notanumber", "--width", "900", "--nope", "1"}, ParseMode::Lenient);
  EXPECT_TRUE(p.ok());
  EXPECT_EQ(p.settings.seed, Settings{}.seed);
  EXPECT_EQ(p.settings.width, 900);
  ASSERT_GE(p.warnings.size(), 2u);
  EXPECT_NE(p.warnings[0].find("--seed"), std::string::npos);
  EXPECT_NE(p.warnings[0].find("default"), std::string::npos);
}

TEST(Settings, UsageListsEveryFlag) {
  const std::string u = settingsUsage();
  for (const char* flag : {"--seed", "--width", "--height", "--frames", "--screenshot", "--stats", "--script", "--pos"}) {
    EXPECT_NE(u.find(flag), std::string::npos) << flag;
  }
}

}  // namespace
}  // namespace sky
