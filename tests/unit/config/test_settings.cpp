// The one settings parser: desktop flags (strict) and URL parameters (lenient).
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>

#include "core/config/settings.h"
#include "core/terrain/view_range.h"

namespace sky {
namespace {

TEST(Settings, ParsesEveryFormOfFlag) {
  const ParsedSettings p = parseSettings({"--seed", "42", "--width=800", "--height", "600", "--frames", "10",
                                          "--pos", "1.5,-2,1e8", "--heading", "90", "--time", "18.5",
                                          "--msaa", "off", "--view", "1536", "--dt", "0.016"},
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
  EXPECT_EQ(p.settings.viewDistance, 1536.0);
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
  EXPECT_NE(parseSettings({"--moon", "30"}, ParseMode::Strict).error.find("--moon (expected a number 0..29.5)"), std::string::npos);
  EXPECT_EQ(parseSettings({"--moon", "7.4"}, ParseMode::Strict).settings.moonAge, 7.4);
  EXPECT_NE(parseSettings({"stray"}, ParseMode::Strict).error.find("stray"), std::string::npos);
}

TEST(Settings, LenientModeWarnsAndKeepsDefaults) {
  const ParsedSettings p = parseSettings({"--seed", "notanumber", "--width", "900", "--nope", "1"}, ParseMode::Lenient);
  EXPECT_TRUE(p.ok());
  EXPECT_EQ(p.settings.seed, Settings{}.seed);
  EXPECT_EQ(p.settings.width, 900);
  ASSERT_GE(p.warnings.size(), 2u);
  // The page names its URL parameter, not a command-line flag.
  EXPECT_NE(p.warnings[0].find("'seed'"), std::string::npos) << p.warnings[0];
  EXPECT_EQ(p.warnings[0].find("--"), std::string::npos) << p.warnings[0];
  EXPECT_NE(p.warnings[1].find("unknown setting 'nope'"), std::string::npos) << p.warnings[1];
  EXPECT_NE(p.warnings[0].find("keeps its value"), std::string::npos);
}

TEST(Settings, AFlagIsNeverTakenAsTheValueOfTheOneBefore) {
  const ParsedSettings p = parseSettings({"--screenshot", "--seed", "5"}, ParseMode::Strict);
  EXPECT_NE(p.error.find("--screenshot needs a value"), std::string::npos) << p.error;
  EXPECT_EQ(parseSettings({"--screenshot=--odd.png"}, ParseMode::Strict).settings.screenshotPath, "--odd.png");
}

TEST(Settings, ThePageIgnoresFlagsThatNeedFiles) {
  const ParsedSettings p = parseSettings({"--script", "x.txt", "--shader-dir=dir", "--screenshot-dir=shots", "--help",
                                          "--seed", "3"}, ParseMode::Lenient);
  EXPECT_TRUE(p.settings.scriptPath.empty());
  EXPECT_TRUE(p.settings.shaderDir.empty());
  EXPECT_TRUE(p.settings.screenshotDir.empty());
  EXPECT_FALSE(p.helpRequested);
  EXPECT_EQ(p.settings.seed, 3u);
  ASSERT_EQ(p.warnings.size(), 4u);
  EXPECT_NE(p.warnings[0].find("desktop"), std::string::npos);
}

// The command line docs/automation.md documents, flag by flag.
const char* const kEveryFlag[] = {"seed", "terrain", "erosion", "airfields", "width", "height", "frames", "dt", "screenshot", "screenshot-dir",
                                  "stats", "script", "record", "replay", "shader-dir", "pos", "heading", "runway-start", "start-panel", "time", "moon", "view", "lod", "air", "shadows", "trees", "fog-start",
                                  "fog-end", "mouse", "invert-pitch", "flight", "assist", "wireframe", "msaa", "detail", "volume", "audio-out", "hud", "hud-layout",
                                  "paused",
                                  "settings", "export-heightmap", "export-area", "export-cell"};

TEST(Settings, ASaveKeepsCommentsUnknownKeysAndEachLinesPlace) {
  // A newer version's keys, a person's comments and blank lines survive an older version's save.
  const std::string file = "# my settings\r\nseed=7\r\n\nfuture-key=something\nvolume=20\n# the end";
  Settings s = parseSettingsText(file).settings;
  EXPECT_EQ(s.seed, 7u);
  s.volume = 55;
  s.timeOfDay = 9.5;
  const std::string saved = updateSettingsText(file, s);
  EXPECT_EQ(saved.rfind("# my settings\r\nseed=7\r\n\nfuture-key=something\nvolume=55\n# the end\n", 0), 0u) << saved;
  EXPECT_NE(saved.find("\ntime=9.5\n"), std::string::npos) << "an option the file lacked is added";
  const ParsedSettings back = parseSettingsText(saved);
  EXPECT_EQ(back.settings.volume, 55);
  EXPECT_EQ(back.settings.timeOfDay, 9.5);
  EXPECT_EQ(back.settings.seed, 7u);
  EXPECT_EQ(serializeSettings(back.settings).size(), serializeSettings(s).size());
  // Saved again: the same text (nothing appended twice).
  EXPECT_EQ(updateSettingsText(saved, s), saved);
  // No file yet: the whole table.
  EXPECT_EQ(updateSettingsText("", s), serializeSettings(s));
  // A byte-order mark stays in front of the first line.
  EXPECT_EQ(updateSettingsText("\xEF\xBB\xBFseed=3\n", s).rfind("\xEF\xBB\xBFseed=7\n", 0), 0u);
}

TEST(Settings, NumbersAreDecimalWithNoSpacesOrHexadecimal) {
  // One rule for every number: --heading 0x10 was once 16 degrees, " 5" was 5 and "5 " an error.
  for (const char* bad : {"0x10", " 5", "5 ", "1e", "--5", "+-5", "", "nan", "inf"}) {
    EXPECT_FALSE(parseSettings({"--heading", bad}, ParseMode::Strict).ok()) << "heading '" << bad << "'";
    EXPECT_FALSE(parseSettings({"--seed", bad}, ParseMode::Strict).ok()) << "seed '" << bad << "'";
    EXPECT_FALSE(parseSettings({"--volume", bad}, ParseMode::Strict).ok()) << "volume '" << bad << "'";
  }
  EXPECT_EQ(parseSettings({"--heading", "-12.5"}, ParseMode::Strict).settings.headingDegrees, -12.5);
  EXPECT_EQ(parseSettings({"--heading", "1e1"}, ParseMode::Strict).settings.headingDegrees, 10.0);
  EXPECT_EQ(parseSettings({"--seed", "+42"}, ParseMode::Strict).settings.seed, 42u);
  EXPECT_EQ(parseSettings({"--volume", "7"}, ParseMode::Strict).settings.volume, 7);
}

TEST(Settings, TheVolumeIsSavedWithinItsRangeAndTheWavIsADesktopFlag) {
  const ParsedSettings p = parseSettings({"--volume", "35", "--audio-out", "flight.wav"}, ParseMode::Strict);
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.settings.volume, 35);
  EXPECT_EQ(p.settings.audioOutPath, "flight.wav");
  EXPECT_EQ(p.given, (std::vector<std::string>{"volume", "audio-out"}));
  EXPECT_EQ(Settings{}.volume, 80);
  EXPECT_NE(serializeSettings(p.settings).find("volume=35\n"), std::string::npos);
  EXPECT_EQ(serializeSettings(p.settings).find("audio-out"), std::string::npos);
  EXPECT_FALSE(parseSettings({"--volume", "101"}, ParseMode::Strict).ok());
  EXPECT_FALSE(parseSettings({"--volume", "loud"}, ParseMode::Strict).ok());
  // The page: a bad ?volume= is a warning and the default stays; no WAV from a link.
  const ParsedSettings page = parseSettings({"--volume=-5", "--audio-out=x.wav"}, ParseMode::Lenient);
  EXPECT_EQ(page.settings.volume, 80);
  EXPECT_TRUE(page.settings.audioOutPath.empty());
  EXPECT_EQ(page.warnings.size(), 2u);
  EXPECT_TRUE(page.given.empty());
  const SettingRange r = settingRange(&Settings::volume);
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_EQ(r.hi, 100.0);
}

TEST(Settings, TheHeightmapExportIsDesktopFlagsNeverSaved) {
  const ParsedSettings p = parseSettings({"--export-heightmap", "out.png", "--export-area", "1000,-2000.5,512",
                                          "--export-cell", "8"}, ParseMode::Strict);
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.settings.exportHeightmapPath, "out.png");
  ASSERT_TRUE(p.settings.exportArea.has_value());
  EXPECT_EQ(*p.settings.exportArea, glm::dvec3(1000.0, -2000.5, 512.0)) << "(x, z, size)";
  EXPECT_EQ(p.settings.exportCell, 8.0);
  EXPECT_EQ(Settings{}.exportCell, 4.0) << "the finest level's grid by default";
  EXPECT_EQ(serializeSettings(p.settings).find("export"), std::string::npos) << "never persisted";
  EXPECT_FALSE(usesSavedSettings(p.settings)) << "an automation run: the same on every machine";
  const std::string bad = parseSettings({"--export-area", "1,2"}, ParseMode::Strict).error;
  EXPECT_NE(bad.find("--export-area"), std::string::npos) << bad;
  EXPECT_NE(bad.find("X,Z,SIZE"), std::string::npos) << bad;
  EXPECT_NE(parseSettings({"--export-cell", "-1"}, ParseMode::Strict).error.find("--export-cell"), std::string::npos);
  const ParsedSettings page = parseSettings({"--export-heightmap=out.png", "--export-area=0,0,64", "--export-cell=8"},
                                            ParseMode::Lenient);
  EXPECT_TRUE(page.settings.exportHeightmapPath.empty());
  EXPECT_FALSE(page.settings.exportArea.has_value());
  ASSERT_EQ(page.warnings.size(), 3u);
  EXPECT_NE(page.warnings[0].find("desktop"), std::string::npos) << page.warnings[0];
}

TEST(Settings, ASettingWithNoNameIsCalledThat) {
  // The page's ?=5 arrives as --=5.
  const ParsedSettings page = parseSettings({"--=5", "--seed=9"}, ParseMode::Lenient);
  ASSERT_EQ(page.warnings.size(), 1u);
  EXPECT_EQ(page.warnings[0], "a setting with no name (its value '5')");
  EXPECT_EQ(page.settings.seed, 9u) << "the rest still counts";
  EXPECT_EQ(parseSettings({"--=5"}, ParseMode::Strict).error, "a flag with no name (its value '5')");
}

TEST(Settings, AStartHigherThanTheAirCarriesIsRefusedByName) {
  const ParsedSettings high = parseSettings({"--pos", "0,1e5,0"}, ParseMode::Strict);
  EXPECT_NE(high.error.find("--pos"), std::string::npos) << high.error;
  EXPECT_NE(high.error.find("50000"), std::string::npos) << high.error;
  const ParsedSettings page = parseSettings({"--pos", "1e10,1e10,1e10"}, ParseMode::Lenient);
  EXPECT_FALSE(page.settings.startPosition.has_value()) << "the page warns and keeps the default start";
  EXPECT_EQ(page.warnings.size(), 1u);
  const ParsedSettings top = parseSettings({"--pos", "1e10,50000,-1e10"}, ParseMode::Strict);
  ASSERT_TRUE(top.ok()) << top.error;
  EXPECT_EQ(top.settings.startPosition->y, 50000.0);
}

TEST(Settings, ErosionIsAPersistedSwitchOnByDefault) {
  EXPECT_TRUE(Settings{}.erosion);
  const ParsedSettings off = parseSettings({"--erosion", "off"}, ParseMode::Strict);
  ASSERT_TRUE(off.ok()) << off.error;
  EXPECT_FALSE(off.settings.erosion);
  EXPECT_NE(serializeSettings(off.settings).find("erosion=off\n"), std::string::npos);
  const ParsedSettings back = parseSettingsText(serializeSettings(off.settings));
  EXPECT_FALSE(back.settings.erosion);
  EXPECT_NE(parseSettings({"--erosion", "yes please"}, ParseMode::Strict).error.find("--erosion"), std::string::npos);
  const ParsedSettings page = parseSettings({"--erosion=maybe"}, ParseMode::Lenient);
  EXPECT_TRUE(page.settings.erosion) << "a bad value keeps the default";
  EXPECT_EQ(page.warnings.size(), 1u);
}

TEST(Settings, FlightModelIsAPresetByName) {
  EXPECT_EQ(Settings{}.flight, FlightPreset::Aero);
  EXPECT_TRUE(Settings{}.assist);
  const ParsedSettings classic = parseSettings({"--flight", "classic", "--assist", "off"}, ParseMode::Strict);
  ASSERT_TRUE(classic.ok()) << classic.error;
  EXPECT_EQ(classic.settings.flight, FlightPreset::Classic);
  EXPECT_NE(serializeSettings(classic.settings).find("flight=classic"), std::string::npos);
  const ParsedSettings aero = parseSettings({"--flight", "aero", "--assist", "off"}, ParseMode::Strict);
  ASSERT_TRUE(aero.ok()) << aero.error;
  EXPECT_EQ(aero.settings.flight, FlightPreset::Aero);
  EXPECT_FALSE(aero.settings.assist);
  const ParsedSettings bad = parseSettings({"--flight", "jet"}, ParseMode::Strict);
  EXPECT_NE(bad.error.find("--flight"), std::string::npos) << bad.error;
  EXPECT_NE(bad.error.find("classic or aero"), std::string::npos) << bad.error;
  const ParsedSettings page = parseSettings({"--flight=glider"}, ParseMode::Lenient);
  EXPECT_TRUE(page.ok());
  EXPECT_EQ(page.settings.flight, FlightPreset::Aero) << "a bad value keeps the default";
  EXPECT_EQ(page.warnings.size(), 1u);
  EXPECT_NE(serializeSettings(aero.settings).find("flight=aero"), std::string::npos);
}

TEST(Settings, TheAirIsScatteringByDefaultAndFogByName) {
  EXPECT_EQ(Settings{}.air, AirPreset::Scattering);
  const ParsedSettings fog = parseSettings({"--air", "fog", "--terrain", "classic"}, ParseMode::Strict);
  ASSERT_TRUE(fog.ok()) << fog.error;
  EXPECT_EQ(fog.settings.air, AirPreset::Fog);
  EXPECT_NE(serializeSettings(fog.settings).find("air=fog"), std::string::npos);
  EXPECT_EQ(parseSettingsText("air=fog\n").settings.air, AirPreset::Fog) << "persisted";
  const ParsedSettings bad = parseSettings({"--air", "smog"}, ParseMode::Strict);
  EXPECT_EQ(bad.error, "invalid value 'smog' for --air (expected scattering or fog)");
  const ParsedSettings page = parseSettings({"--air=smog"}, ParseMode::Lenient);
  EXPECT_TRUE(page.ok());
  EXPECT_EQ(page.settings.air, AirPreset::Scattering) << "a bad value keeps the default";
  ASSERT_EQ(page.warnings.size(), 1u);
  EXPECT_NE(page.warnings[0].find("'air'"), std::string::npos) << page.warnings[0];
  EXPECT_NE(settingsUsage().find("--air MODEL"), std::string::npos);
  EXPECT_NE(settingsUsage().find("(default scattering)"), std::string::npos);
}

TEST(Settings, ShadowsAreAutoByDefaultAndPersistByName) {
  EXPECT_EQ(Settings{}.shadows, ShadowQuality::Auto);
  for (const auto& [q, name] : kShadowQualities) {
    const ParsedSettings s = parseSettings({"--shadows", shadowQualityName(q)}, ParseMode::Strict);
    ASSERT_TRUE(s.ok()) << s.error;
    EXPECT_EQ(s.settings.shadows, q);
    EXPECT_EQ(parseSettingsText(serializeSettings(s.settings)).settings.shadows, q) << "persisted";
  }
  const ParsedSettings bad = parseSettings({"--shadows", "ultra"}, ParseMode::Strict);
  EXPECT_EQ(bad.error, "invalid value 'ultra' for --shadows (expected auto or off or low or high)");
  const ParsedSettings page = parseSettings({"--shadows=ultra"}, ParseMode::Lenient);
  EXPECT_TRUE(page.ok());
  EXPECT_EQ(page.settings.shadows, ShadowQuality::Auto) << "a bad value keeps the default";
  EXPECT_EQ(page.warnings.size(), 1u);
  EXPECT_NE(settingsUsage().find("--shadows QUALITY"), std::string::npos);
}

TEST(Settings, AutoTreesAndShadowsAreWhatTheHostPicksAndClassicHasNoTreesUnlessAsked) {
  const auto parsed = [](std::vector<std::string> args) {
    const ParsedSettings p = parseSettings(args, ParseMode::Strict);
    EXPECT_TRUE(p.ok()) << p.error;
    return p.settings;
  };
  EXPECT_EQ(resolvedTrees(parsed({"--terrain", "continents"}), TreeQuality::Low), TreeQuality::Low);
  EXPECT_EQ(resolvedTrees(parsed({"--terrain", "classic"}), TreeQuality::High), TreeQuality::Off);
  EXPECT_EQ(resolvedTrees(parsed({"--terrain", "classic", "--trees", "high"}), TreeQuality::Low), TreeQuality::High);
  EXPECT_EQ(resolvedTrees(parsed({"--trees", "off"}), TreeQuality::High), TreeQuality::Off);
  EXPECT_EQ(resolvedShadows(parsed({}), ShadowQuality::Low), ShadowQuality::Low);
  EXPECT_EQ(resolvedShadows(parsed({"--shadows", "off"}), ShadowQuality::High), ShadowQuality::Off);
}

TEST(Settings, TheStartPanelShowsToAPersonWhereNoPlaceWasAsked) {
  const auto shows = [](std::vector<std::string> args) {
    const ParsedSettings p = parseSettings(args, ParseMode::Strict);
    EXPECT_TRUE(p.ok()) << p.error;
    return showsStartPanel(p.settings);
  };
  EXPECT_TRUE(shows({}));
  EXPECT_FALSE(shows({"--pos", "0,300,0"})) << "a place asked for is flown at once";
  EXPECT_FALSE(shows({"--frames", "10"})) << "auto: automation opens without it";
  EXPECT_TRUE(shows({"--frames", "10", "--start-panel", "on"}));
  EXPECT_FALSE(shows({"--start-panel", "off"}));
  EXPECT_FALSE(shows({"--hud", "off"})) << "no HUD, no panel";
  const Settings off = parseSettings({"--start-panel", "off"}, ParseMode::Strict).settings;
  EXPECT_EQ(parseSettingsText(serializeSettings(off)).settings.startPanel, StartPanelMode::Auto) << "a run's choice, not saved";
  EXPECT_EQ(parseSettings({"--start-panel", "maybe"}, ParseMode::Strict).error,
            "invalid value 'maybe' for --start-panel (expected auto or on or off)");
}

TEST(Settings, TreesAreAutoByDefaultAndPersistByName) {
  EXPECT_EQ(Settings{}.trees, TreeQuality::Auto);
  for (const auto& [q, name] : kTreeQualities) {
    const ParsedSettings s = parseSettings({"--trees", treeQualityName(q)}, ParseMode::Strict);
    ASSERT_TRUE(s.ok()) << s.error;
    EXPECT_EQ(s.settings.trees, q);
    EXPECT_EQ(parseSettingsText(serializeSettings(s.settings)).settings.trees, q) << "persisted";
  }
  EXPECT_EQ(parseSettings({"--trees", "many"}, ParseMode::Strict).error,
            "invalid value 'many' for --trees (expected auto or off or low or high)");
  const ParsedSettings page = parseSettings({"--trees=many"}, ParseMode::Lenient);
  EXPECT_TRUE(page.ok());
  EXPECT_EQ(page.settings.trees, TreeQuality::Auto) << "a bad value keeps the default";
  EXPECT_EQ(page.warnings.size(), 1u);
}

TEST(Settings, HudLayoutIsChosenByNameOrByTheViewsSize) {
  EXPECT_EQ(Settings{}.hudLayout, HudLayout::Auto);
  const ParsedSettings hidden = parseSettings({"--hud-layout", "hidden"}, ParseMode::Strict);
  ASSERT_TRUE(hidden.ok()) << hidden.error;
  EXPECT_EQ(hidden.settings.hudLayout, HudLayout::Hidden);
  const ParsedSettings bad = parseSettings({"--hud-layout", "tiny"}, ParseMode::Strict);
  EXPECT_NE(bad.error.find("auto or pilot or full or compact or hidden"), std::string::npos) << bad.error;
  // Auto: compact under 900 x 500 interface units, so a 1800 x 900 phone page at ratio 2 is
  // compact; the pilot's elsewhere (the developer's figures are the full layout's, behind H).
  EXPECT_EQ(effectiveHudLayout(HudLayout::Auto, 640, 360, 1.0f), HudLayout::Compact);
  EXPECT_EQ(effectiveHudLayout(HudLayout::Auto, 1280, 720, 1.0f), HudLayout::Pilot);
  EXPECT_EQ(effectiveHudLayout(HudLayout::Auto, 1280, 720, 2.0f), HudLayout::Compact);
  EXPECT_EQ(effectiveHudLayout(HudLayout::Auto, 1280, 480, 1.0f), HudLayout::Compact);
  EXPECT_EQ(effectiveHudLayout(HudLayout::Full, 320, 200, 1.0f), HudLayout::Full) << "a choice is a choice";
  EXPECT_EQ(nextHudLayout(HudLayout::Pilot), HudLayout::Full);
  EXPECT_EQ(nextHudLayout(HudLayout::Full), HudLayout::Compact);
  EXPECT_EQ(nextHudLayout(HudLayout::Compact), HudLayout::Hidden);
  EXPECT_EQ(nextHudLayout(HudLayout::Hidden), HudLayout::Pilot);
}

TEST(Settings, UsageListsEveryFlagAndNothingElse) {
  const std::string u = settingsUsage();
  int listed = 0;
  for (std::size_t at = u.find("  --"); at != std::string::npos; at = u.find("\n  --", at + 1)) ++listed;
  EXPECT_EQ(listed, static_cast<int>(std::size(kEveryFlag)) + 1);  // and --help
  for (const char* flag : kEveryFlag) {
    EXPECT_NE(u.find(std::string("  --") + flag + " "), std::string::npos) << flag;
    // Each listed flag is one the parser knows.
    EXPECT_EQ(parseSettings({std::string("--") + flag + "=x"}, ParseMode::Strict).error.find("unknown flag"),
              std::string::npos) << flag;
  }
  EXPECT_NE(u.find("--help"), std::string::npos);
  EXPECT_NE(u.find("512..100000"), std::string::npos) << "ranges come from the table";
  EXPECT_NE(u.find("at most 6144 with --lod off"), std::string::npos) << "the mode's limit is told";
}

TEST(Settings, MessagesQuoteAHugeValueShortened) {
  const std::string huge(1 << 20, '7');
  const std::string error = parseSettings({"--seed", huge}, ParseMode::Strict).error;
  EXPECT_NE(error.find("--seed"), std::string::npos);
  EXPECT_LT(error.size(), 300u);
  EXPECT_NE(error.find("1048576 bytes"), std::string::npos) << error;
}

}  // namespace
}  // namespace sky

namespace sky {
namespace {

TEST(SettingsPersistence, RoundTripsWhatThePanelChanges) {
  Settings s;
  s.seed = 777;
  s.viewDistance = 3072;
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
  EXPECT_EQ(back.settings.viewDistance, 3072.0);
  EXPECT_EQ(back.settings.timeOfDay, 7.25);
  EXPECT_EQ(back.settings.mouseSensitivity, 4.5);
  EXPECT_TRUE(back.settings.invertPitch);
  EXPECT_FALSE(back.settings.msaa);
  EXPECT_TRUE(back.settings.wireframe);
  EXPECT_EQ(back.settings.fogStart, 300.0);
  EXPECT_EQ(back.settings.fogEnd, 1800.0);
}

TEST(SettingsPersistence, AViewSavedInTilesKeepsItsMeaning) {
  // Before the view distance was in metres it was in tiles of 256 m: view=8 is 2048 m.
  const ParsedSettings p = parseSettingsText("view=8\n");
  EXPECT_TRUE(p.warnings.empty());
  EXPECT_EQ(p.settings.viewDistance, 2048.0);
  EXPECT_EQ(parseSettings({"--view", "24"}, ParseMode::Lenient).settings.viewDistance, 6144.0) << "an old link";
  EXPECT_EQ(parseSettings({"--view", "1000"}, ParseMode::Strict).settings.viewDistance, 1000.0);
  // A flag typed now takes metres only, as --help says: 24 is no longer 24 tiles.
  const ParsedSettings typed = parseSettings({"--view", "24"}, ParseMode::Strict);
  EXPECT_NE(typed.error.find("--view"), std::string::npos) << typed.error;
  EXPECT_NE(typed.error.find("512"), std::string::npos) << typed.error;
}

TEST(SettingsPersistence, ByteOrderMarkDoesNotCostTheFirstLine) {
  const ParsedSettings p = parseSettingsText("\xEF\xBB\xBFseed=31\ntime=6\n");
  EXPECT_TRUE(p.warnings.empty()) << p.warnings[0];
  EXPECT_EQ(p.settings.seed, 31u);
}

TEST(SettingsPersistence, SavesWhatThePanelChangedOverWhatWasStored) {
  // Stored: seed 5. This run: --time 9 on the command line, then the panel moves the time of
  // day and the view. Saved: the panel's values, the stored seed, never the command line's.
  Settings stored;
  stored.seed = 5;
  Settings run = stored;
  run.timeOfDay = 9.0;  // from the command line
  const Settings before = run;
  Settings after = run;
  after.timeOfDay = 4.3;
  after.viewDistance = 4096.0;
  const Settings saved = withChangedSettings(before, after, stored);
  EXPECT_EQ(saved.seed, 5u);
  EXPECT_EQ(saved.timeOfDay, 4.3);
  EXPECT_EQ(saved.viewDistance, 4096.0);
  EXPECT_EQ(withChangedSettings(before, run, stored).timeOfDay, stored.timeOfDay) << "the command line was saved";
}

TEST(SettingsPersistence, TypedValuesAreClampedToTheFlagsLimits) {
  Settings s;
  s.fogEnd = 1e30;
  s.viewDistance = 60 * 256.0;
  s.lod = false;  // the original design's circle of tiles: at most 6 km
  s.timeOfDay = std::nan("");
  s.mouseSensitivity = -3.0;
  const Settings c = clampSettings(s);
  EXPECT_EQ(c.fogEnd, 100000.0);
  EXPECT_EQ(c.viewDistance, 6144.0);
  EXPECT_EQ(c.timeOfDay, Settings{}.timeOfDay);
  EXPECT_EQ(c.mouseSensitivity, 0.5);
  // What is clamped parses back as a flag would.
  EXPECT_TRUE(parseSettingsText(serializeSettings(c)).warnings.empty());
}

TEST(SettingsPersistence, OnlyInteractiveRunsOrANamedFileUseSavedSettings) {
  Settings s;
  EXPECT_TRUE(usesSavedSettings(s));
  s.frames = 10;
  EXPECT_FALSE(usesSavedSettings(s));
  s.settingsPath = "x.ini";
  EXPECT_TRUE(usesSavedSettings(s));
}

TEST(Settings, GroundDetailIsOnUnlessTurnedOffAndPersists) {
  EXPECT_TRUE(Settings{}.detail);
  const ParsedSettings off = parseSettings({"--detail", "off"}, ParseMode::Strict);
  ASSERT_TRUE(off.ok()) << off.error;
  EXPECT_FALSE(off.settings.detail);
  EXPECT_FALSE(parseSettingsText(serializeSettings(off.settings)).settings.detail) << "saved and read back";
  EXPECT_FALSE(parseSettings({"--detail", "off"}, ParseMode::Lenient).settings.detail) << "a URL parameter too";
  EXPECT_FALSE(parseSettings({"--detail", "maybe"}, ParseMode::Strict).ok());
}

TEST(Settings, TheViewReachesFurtherWithTheLevelOfDetail) {
  const ParsedSettings on = parseSettings({"--view", "30000", "--lod", "on"}, ParseMode::Strict);
  ASSERT_TRUE(on.ok()) << on.error;
  EXPECT_TRUE(on.settings.lod);
  EXPECT_EQ(clampSettings(on.settings).viewDistance, 30000.0);
  EXPECT_EQ(settingRange(&Settings::viewDistance, on.settings).hi, kMaxLodViewMetres);
  Settings off = on.settings;
  off.lod = false;
  EXPECT_EQ(clampSettings(off).viewDistance, kMaxViewMetres) << "6144 m is the limit without it";
  EXPECT_EQ(settingRange(&Settings::viewDistance, off).hi, kMaxViewMetres);
  EXPECT_EQ(viewRangeFor(TerrainParams{}, 30000.0, 0.0, 0.0, false).loadMetres, kMaxViewMetres);
  EXPECT_EQ(viewRangeFor(TerrainParams{}, 30000.0, 0.0, 0.0, true).loadMetres, 30000.0);
  EXPECT_FALSE(parseSettings({"--view", "100001"}, ParseMode::Strict).ok());
  // Persisted like the others.
  EXPECT_TRUE(parseSettingsText(serializeSettings(on.settings)).settings.lod);
  EXPECT_FALSE(parseSettings({"--lod", "off"}, ParseMode::Lenient).settings.lod) << "a URL parameter too";
  // The far view is the default; asking more than the design's circle draws is said, not hidden.
  EXPECT_TRUE(Settings{}.lod);
  EXPECT_GE(Settings{}.viewDistance, 30000.0);
  EXPECT_EQ(viewLimitWarning(on.settings, ParseMode::Strict), "");
  EXPECT_EQ(viewLimitWarning(off, ParseMode::Strict), "a view of 30000 m needs --lod on; with it off the view is 6144 m");
  EXPECT_NE(viewLimitWarning(off, ParseMode::Lenient).find("'lod' on"), std::string::npos);
  EXPECT_EQ(viewLimitWarning(clampSettings(off), ParseMode::Strict), "");
}

TEST(Settings, TheTerrainPresetIsAFlagAURLParameterAndPersists) {
  const ParsedSettings classic = parseSettings({"--terrain", "classic"}, ParseMode::Strict);
  ASSERT_TRUE(classic.ok()) << classic.error;
  EXPECT_EQ(classic.settings.terrain, TerrainPreset::Classic);
  EXPECT_EQ(parseSettings({"--terrain=continents"}, ParseMode::Strict).settings.terrain, TerrainPreset::Continents);
  EXPECT_EQ(parseSettings({"--terrain", "bogus"}, ParseMode::Strict).error,
            "invalid value 'bogus' for --terrain (expected classic or continents)");
  // In the page a bad value warns and the setting keeps its value.
  Settings base;
  base.terrain = TerrainPreset::Continents;
  const ParsedSettings page = parseSettings({"--terrain", "Classic"}, ParseMode::Lenient, base);
  ASSERT_EQ(page.warnings.size(), 1u);
  EXPECT_NE(page.warnings[0].find("'terrain'"), std::string::npos) << page.warnings[0];
  EXPECT_EQ(page.settings.terrain, TerrainPreset::Continents);
  EXPECT_EQ(parseSettings({"--terrain", "classic"}, ParseMode::Lenient, base).settings.terrain, TerrainPreset::Classic);
  // Saved and read back, and a panel change of it is saved like the seed's.
  for (const auto& [p, name] : kTerrainPresets) {
    Settings s;
    s.terrain = p;
    EXPECT_NE(serializeSettings(s).find(std::string("terrain=") + terrainPresetName(p) + "\n"), std::string::npos);
    const ParsedSettings back = parseSettingsText(serializeSettings(s));
    EXPECT_TRUE(back.warnings.empty());
    EXPECT_EQ(back.settings.terrain, p);
  }
  Settings after;
  after.terrain = TerrainPreset::Classic == Settings{}.terrain ? TerrainPreset::Continents : TerrainPreset::Classic;
  EXPECT_EQ(withChangedSettings(Settings{}, after, Settings{}).terrain, after.terrain);
  EXPECT_NE(settingsUsage().find(std::string("default ") + terrainPresetName(Settings{}.terrain) + ")"), std::string::npos);
  // The world built for the far view is the default (#13); classic is one flag away.
  EXPECT_EQ(Settings{}.terrain, TerrainPreset::Continents);
}

// Settings files saved before continents (and aero) were the defaults: one that names classic
// keeps it, one from before the setting existed (no terrain or flight line) opens the new default.
TEST(SettingsPersistence, FilesFromBeforeTheDefaultChangeStillLoad) {
  const ParsedSettings named = parseSettingsText("seed=12\nterrain=classic\nview=2000\n");
  EXPECT_TRUE(named.warnings.empty());
  EXPECT_EQ(named.settings.terrain, TerrainPreset::Classic);
  EXPECT_EQ(named.settings.seed, 12u);
  const ParsedSettings older = parseSettingsText("seed=12\nview=2000\n");
  EXPECT_TRUE(older.warnings.empty());
  EXPECT_EQ(older.settings.terrain, TerrainPreset::Continents);
  EXPECT_EQ(older.settings.viewDistance, 2000.0);
  // The same for the flight model once aero became the default (#15).
  EXPECT_EQ(older.settings.flight, FlightPreset::Aero);
  const ParsedSettings arcade = parseSettingsText("seed=12\nflight=classic\n");
  EXPECT_TRUE(arcade.warnings.empty());
  EXPECT_EQ(arcade.settings.flight, FlightPreset::Classic);
}

TEST(SettingsPersistence, BadLinesWarnAndFallBackToDefaults) {
  const ParsedSettings p = parseSettingsText("seed=12\nview=999999\ngarbage\nmouse=abc\nscreenshot=/tmp/x.png\n\r\n# comment\ntime=9\n");
  EXPECT_EQ(p.settings.seed, 12u);
  EXPECT_EQ(p.settings.viewDistance, Settings{}.viewDistance);
  EXPECT_EQ(p.settings.mouseSensitivity, Settings{}.mouseSensitivity);
  EXPECT_TRUE(p.settings.screenshotPath.empty());  // not a persisted setting
  EXPECT_EQ(p.settings.timeOfDay, 9.0);
  ASSERT_EQ(p.warnings.size(), 4u);
  EXPECT_NE(p.warnings[0].find("line 2"), std::string::npos);
  EXPECT_NE(p.warnings[0].find("'view'"), std::string::npos);
  EXPECT_NE(p.warnings[1].find("line 3"), std::string::npos);
}

TEST(SettingsPersistence, CommandLineWinsOverStoredSettings) {
  const ParsedSettings stored = parseSettingsText("seed=5\nview=2560\n");
  const ParsedSettings p = parseSettings({"--seed", "6"}, ParseMode::Strict, stored.settings);
  EXPECT_EQ(p.settings.seed, 6u);
  EXPECT_EQ(p.settings.viewDistance, 2560.0);
}

}  // namespace
}  // namespace sky
