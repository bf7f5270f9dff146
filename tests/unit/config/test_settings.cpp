// The one settings parser: desktop flags (strict) and URL parameters (lenient).
#include <gtest/gtest.h>

#include "core/config/settings.h"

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

TEST(Settings, AFlagIsNeverTakenAsTheValueOfTheOneBefore) {
  const ParsedSettings p = parseSettings({"--screenshot", "--seed", "5"}, ParseMode::Strict);
  EXPECT_NE(p.error.find("--screenshot needs a value"), std::string::npos) << p.error;
  EXPECT_EQ(parseSettings({"--screenshot=--odd.png"}, ParseMode::Strict).settings.screenshotPath, "--odd.png");
}

TEST(Settings, ThePageIgnoresFlagsThatNeedFiles) {
  const ParsedSettings p = parseSettings({"--script", "x.txt", "--shader-dir=dir", "--help", "--seed", "3"}, ParseMode::Lenient);
  EXPECT_TRUE(p.settings.scriptPath.empty());
  EXPECT_TRUE(p.settings.shaderDir.empty());
  EXPECT_FALSE(p.helpRequested);
  EXPECT_EQ(p.settings.seed, 3u);
  ASSERT_EQ(p.warnings.size(), 3u);
  EXPECT_NE(p.warnings[0].find("desktop"), std::string::npos);
}

TEST(Settings, UsageListsEveryFlag) {
  const std::string u = settingsUsage();
  for (const char* flag : {"--seed", "--width", "--height", "--frames", "--screenshot", "--stats", "--script", "--pos"}) {
    EXPECT_NE(u.find(flag), std::string::npos) << flag;
  }
}

}  // namespace
}  // namespace sky

namespace sky {
namespace {

TEST(SettingsPersistence, RoundTripsWhatThePanelChanges) {
  Settings s;
  s.seed = 777;
  s.viewDistanceTiles = 12;
  s.timeOfDay = 7.25;
  s.mouseSensitivity = 4.5;
  s.invertPitch = true;
  s.msaa = false;
  s.wireframe = true;
  s.fogStart = 300;
  s.fogEnd = 1800;
  const ParsedSettings back = parseSettingsText(serializeSettings(s));
  EXPECT_TRUE(back.warnings.empty());
  EXPECT_EQ(back.settings.seed, 777u);
  EXPECT_EQ(back.settings.viewDistanceTiles, 12);
  EXPECT_EQ(back.settings.timeOfDay, 7.25);
  EXPECT_EQ(back.settings.mouseSensitivity, 4.5);
  EXPECT_TRUE(back.settings.invertPitch);
  EXPECT_FALSE(back.settings.msaa);
  EXPECT_TRUE(back.settings.wireframe);
  EXPECT_EQ(back.settings.fogEnd, 1800.0);
}

TEST(SettingsPersistence, BadLinesWarnAndFallBackToDefaults) {
  const ParsedSettings p = parseSettingsText("seed=12\nview=999\ngarbage\nmouse=abc\nscreenshot=/tmp/x.png\n\r\n# comment\ntime=9\n");
  EXPECT_EQ(p.settings.seed, 12u);
  EXPECT_EQ(p.settings.viewDistanceTiles, Settings{}.viewDistanceTiles);
  EXPECT_EQ(p.settings.mouseSensitivity, Settings{}.mouseSensitivity);
  EXPECT_TRUE(p.settings.screenshotPath.empty());  // not a persisted setting
  EXPECT_EQ(p.settings.timeOfDay, 9.0);
  ASSERT_EQ(p.warnings.size(), 4u);
  EXPECT_NE(p.warnings[0].find("line 2"), std::string::npos);
  EXPECT_NE(p.warnings[0].find("--view"), std::string::npos);
  EXPECT_NE(p.warnings[1].find("line 3"), std::string::npos);
}

TEST(SettingsPersistence, CommandLineWinsOverStoredSettings) {
  const ParsedSettings stored = parseSettingsText("seed=5\nview=10\n");
  const ParsedSettings p = parseSettings({"--seed", "6"}, ParseMode::Strict, stored.settings);
  EXPECT_EQ(p.settings.seed, 6u);
  EXPECT_EQ(p.settings.viewDistanceTiles, 10);
}

}  // namespace
}  // namespace sky
