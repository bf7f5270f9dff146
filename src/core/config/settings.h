// One settings struct, read by the command line, the page's URL parameters, the settings file
// and the HUD, and one table of options (settings.cpp) that every one of them reads: each
// option knows its field, its range, whether it persists and whether it is desktop-only. The
// struct's member initialisers are the defaults.
// The same parser serves flags and URL parameters: strictly on the desktop (a bad flag is an
// error, exit 2) and leniently in the page (a bad value becomes a visible warning and the
// default stays).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/config/named.h"
#include "core/flight/flight_preset.h"
#include "core/sky/air_preset.h"
#include "core/sky/night.h"
#include "core/sky/shadow_cascades.h"
#include "core/terrain/terrain_preset.h"
#include "core/terrain/tree.h"

namespace sky {

// The start panel (fly / pick a place / settings) of a run that starts where no --pos says: auto
// shows it to a person (not to a --frames run), on in every run (its tests), off never.
enum class StartPanelMode { Auto, On, Off };
inline constexpr Named<StartPanelMode> kStartPanelModes[] = {
    {StartPanelMode::Auto, "auto"}, {StartPanelMode::On, "on"}, {StartPanelMode::Off, "off"}};

// How much the HUD shows: the pilot's (speed, altitude, heading, climb, throttle and a landing
// hint near a runway), the full one (the pilot's figures and the developer's: frame times,
// tiles, draws, level of detail), a compact one for small views, or none. Auto is compact on
// small views (under 900 x 500 interface units), the pilot's elsewhere; H cycles pilot, full,
// compact, hidden.
enum class HudLayout { Auto, Pilot, Full, Compact, Hidden };
inline constexpr Named<HudLayout> kHudLayouts[] = {{HudLayout::Auto, "auto"},
                                                   {HudLayout::Pilot, "pilot"},
                                                   {HudLayout::Full, "full"},
                                                   {HudLayout::Compact, "compact"},
                                                   {HudLayout::Hidden, "hidden"}};
inline const char* hudLayoutName(HudLayout layout) { return nameIn(kHudLayouts, layout); }
// The layout `chosen` means in a view of `width` x `height` pixels at `uiScale`: auto is
// compact below 900 x 500 interface units, full above.
HudLayout effectiveHudLayout(HudLayout chosen, float width, float height, float uiScale);
// The layout H switches to from `shown`: full, compact, hidden, full (never back to auto).
HudLayout nextHudLayout(HudLayout shown);

struct Settings {
  std::uint32_t seed = 1;
  TerrainPreset terrain = TerrainPreset::Continents;  // the world's height function and colours (classic: the original design's)
  bool erosion = true;               // continents: the erosion filter's gullies and spurs (core/terrain/erosion.h)
  bool airfields = true;             // continents: runways on levelled ground (core/terrain/airfields.h)
  int width = 1280, height = 720;    // window size in screen units (desktop)
  int frames = 0;                    // render this many frames then exit; 0 = until closed
  double fixedDt = 0.0;              // seconds simulated per frame, in full; 0 = real time
  std::string screenshotPath;        // PNG of the last frame (desktop)
  std::string screenshotDir;         // every frame as DIR/frame-NNNNNN.png (desktop)
  std::string statsPath;             // JSON stats at exit (desktop)
  std::string scriptPath;            // timed input script
  std::string recordPath;            // the run's flight recording, written at exit (desktop; core/sim/replay.h)
  std::string replayPath;            // a recorded flight to fly again, in its own world
  std::string shaderDir;             // read shaders from here instead of the embedded copies
  std::optional<glm::dvec3> startPosition;  // metres; default: above the terrain at the origin
  double headingDegrees = 0.0;       // 0 faces +x (east), 90 faces +z (south)
  bool runwayStart = true;           // without startPosition: standing on the runway nearest the origin (airfields)
  StartPanelMode startPanel = StartPanelMode::Auto;  // without startPosition: the start panel first
  double timeOfDay = 15.5;           // hours, 0-24
  double moonAge = kDefaultMoonAge;  // days since the new moon (core/sky/night.h)
  double viewDistance = 30000.0;     // metres of terrain around the viewer (core/terrain/view_range.h)
  bool lod = true;                   // quadtree level of detail: views up to 100 km (off: the design's circle of tiles, 6 km)
  AirPreset air = AirPreset::Scattering;  // scattering: the physically based sky and haze; fog: the design's linear fog
  ShadowQuality shadows = ShadowQuality::Auto;  // the sun's shadows; auto: high on the desktop, low in the page
  TreeQuality trees = TreeQuality::Auto;  // the forests; auto: none in classic, high on the desktop, low in the page
  double fogStart = 0.0, fogEnd = 0.0;  // metres, --air fog; 0 = follow the view distance
  double mouseSensitivity = 2.5;     // milliradians of pitch/roll per pixel of mouse motion
  bool invertPitch = false;
  FlightPreset flight = FlightPreset::Aero;  // aero: gravity, lift, stalls; classic: the original design's arcade model
  bool assist = true;                // aero: released controls level the wings and hold the flight path
  bool msaa = true;
  bool wireframe = false;
  bool detail = true;                // procedural close-up detail on the ground (continents); off for slow GPUs
  int volume = 80;                   // the sound's loudness, 0-100 (M mutes)
  std::string audioOutPath;          // the flight's sound as a 16-bit 48 kHz WAV, in step with the simulation (desktop)
  bool volumeGiven = false;          // --volume was on the command line: automation runs use the speakers only then
  bool hud = true;
  HudLayout hudLayout = HudLayout::Auto;
  bool startPaused = false;          // a still scene until P (image tests, screenshots)
  std::string settingsPath;          // where settings persist (desktop); empty = the default place
  // --export-heightmap: write the heights of a square as a 16-bit PNG (and a JSON beside it) and
  // exit, with no window (core/terrain/heightmap.h).
  std::string exportHeightmapPath;
  std::optional<glm::dvec3> exportArea;  // metres: the square's corner x, z and its size, as (x, z, size)
  double exportCell = 4.0;               // metres between samples (4: the finest level's grid)
};

struct ParsedSettings {
  Settings settings;
  std::vector<std::string> warnings;  // lenient mode: one per bad value (default kept)
  std::string error;                  // strict mode: the first problem; empty when fine
  bool helpRequested = false;
  std::vector<std::string> given;     // the options these arguments set, by name
  bool ok() const { return error.empty(); }
};

// Strict (desktop flags): the first problem is an error. Lenient (the page's URL parameters):
// each problem is a warning and the default stays; desktop-only flags (files, --frames,
// --help) are ignored with a warning.
enum class ParseMode { Strict, Lenient };

// Parses `--name value` or `--name=value` arguments (argv without the program name) over `base`.
ParsedSettings parseSettings(const std::vector<std::string>& args, ParseMode mode, const Settings& base = {});

// One of the persisted options (the panel's) set to `value` over `base`, strictly, as a script's
// `set` asks: the error names an option that is not one of them, or what is wrong with the value.
ParsedSettings setSetting(const std::string& name, const std::string& value, const Settings& base);

// Persistence: the persisted options as `name=value` lines (the flag names). Reading is
// lenient: an unknown, unreadable or out-of-range line is a warning and that setting keeps
// its value from `base`.
std::string serializeSettings(const Settings& s);
// The settings file's `text` after a save of `s`: each persisted option's line keeps its place
// with its value now, options it lacks are added at the end, and every other line (comments,
// blank lines, keys this version does not know, such as a newer version's) stays as it was.
std::string updateSettingsText(const std::string& text, const Settings& s);
ParsedSettings parseSettingsText(const std::string& text, const Settings& base = {});

// The persisted options whose value differs between `before` and `after`, copied from
// `after` onto `into`: what a person changed in the panel, over what was stored.
Settings withChangedSettings(const Settings& before, const Settings& after, Settings into);

// Every number brought back into its option's range (a non-finite one to its default), and the
// view distance into its mode's (maxViewMetres: 6144 m with --lod off): for values typed into
// the HUD, which must obey the same limits as the flags.
Settings clampSettings(Settings s);
// What to tell the person when the view asked for is more than its mode draws (--lod off:
// 6144 m, where clampSettings brings it), naming the settings as `mode` does; empty if not.
std::string viewLimitWarning(const Settings& s, ParseMode mode);

// The accepted range of a numeric option, for the HUD's sliders.
struct SettingRange {
  double lo, hi;
};
SettingRange settingRange(double Settings::*field);
SettingRange settingRange(int Settings::*field);
// The same, as `current`'s modes allow (the view distance: maxViewMetres of its --lod).
SettingRange settingRange(double Settings::*field, const Settings& current);

// Runs that read and write saved settings: interactive ones, and automation runs (--frames,
// --export-heightmap) only when --settings names a file, so automation behaves the same on
// every machine.
bool usesSavedSettings(const Settings& s);
// Whether the run opens on the start panel (StartPanelMode; never with the HUD off).
bool showsStartPanel(const Settings& s);
// --trees and --shadows with auto resolved by what the host picks (HostCapabilities' autoTrees
// and autoShadows): `classic` has no trees unless they are asked for.
TreeQuality resolvedTrees(const Settings& s, TreeQuality hostAuto);
ShadowQuality resolvedShadows(const Settings& s, ShadowQuality hostAuto);

std::string settingsUsage();

}  // namespace sky
