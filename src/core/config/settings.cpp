#include "core/config/settings.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>
#include <variant>

#include "core/io/number_text.h"
#include "core/io/quote.h"
#include "core/terrain/view_range.h"  // the view distance's limits

namespace sky {

HudLayout effectiveHudLayout(HudLayout chosen, float width, float height, float uiScale) {
  if (chosen != HudLayout::Auto) return chosen;
  const float scale = uiScale > 0.0f ? uiScale : 1.0f;
  return width / scale < 900.0f || height / scale < 500.0f ? HudLayout::Compact : HudLayout::Pilot;
}

HudLayout nextHudLayout(HudLayout shown) {
  switch (shown) {
    case HudLayout::Pilot: return HudLayout::Full;
    case HudLayout::Full: return HudLayout::Compact;
    case HudLayout::Compact: return HudLayout::Hidden;
    default: return HudLayout::Pilot;
  }
}

namespace {

// ---- The table ------------------------------------------------------------------------------

using Field = std::variant<std::uint32_t Settings::*, int Settings::*, double Settings::*, bool Settings::*,
                           std::string Settings::*, std::optional<glm::dvec3> Settings::*, TerrainPreset Settings::*,
                           FlightPreset Settings::*, HudLayout Settings::*, AirPreset Settings::*,
                           ShadowQuality Settings::*, TreeQuality Settings::*, StartPanelMode Settings::*>;

enum Flags : unsigned {
  kPersisted = 1u << 0,    // saved by the panel, read back from the settings file
  kDesktopOnly = 1u << 1,  // files and run length: the page ignores it with a warning
};

struct Option {
  const char* name;       // the flag without "--", and the settings file's key
  const char* valueHint;  // what the value looks like, for usage and errors
  std::string help;
  Field field;
  double lo = 0.0, hi = 0.0;  // numbers: the accepted range; positions: the largest |coordinate|
  unsigned flags = 0;
  // Numbers: what an older version's value means now (applied before the range check).
  double (*fromOlder)(double) = nullptr;
};

// The view distance was counted in tiles of 256 m (2..24) before it was metres: settings
// files and links of that time keep their meaning.
double viewFromTiles(double v) { return v >= 2 && v <= 24 && v == std::floor(v) ? v * 256.0 : v; }

// 1e10 m: lattice cells are hashed from 32 bits, which the finest octave reaches near 8.6e10 m.
constexpr double kMaxCoordinate = 1e10;
// A start higher than this falls for minutes through air too thin to fly in, towards a ground it
// cannot see (the air's model ends at 100 km).
constexpr double kMaxStartHeight = 50000.0;

std::string formatNumber(double v);  // below, with the values

// "trees to 450 m, cards to 2000 m, shadows in 2 cascades": where --trees draws (core/terrain/tree.h's bands).
std::string bandsText(TreeQuality q) {
  const TreeBands b = treeBands(q);
  return "trees to " + formatNumber(b.meshEnd) + " m, cards to " + formatNumber(b.cardEnd) + " m, shadows in " +
         formatNumber(b.shadowCascades) + (b.shadowCascades == 1 ? " cascade" : " cascades");
}

const std::vector<Option>& options() {
  static const std::vector<Option> table = {
      {"seed", "N", "world seed", &Settings::seed, 0, 4294967295.0, kPersisted},
      {"terrain", "PRESET", "the world: classic (the original design's hills) or continents (coasts, ranges, plains)",
       &Settings::terrain, 0, 0, kPersisted},
      {"erosion", "on|off", "continents: gullies and spurs carved by water into every slope (the erosion filter)",
       &Settings::erosion, 0, 0, kPersisted},
      {"airfields", "on|off", "continents: runways on levelled ground, some tens of kilometres apart", &Settings::airfields, 0, 0,
       kPersisted},
      {"width", "W", "window width", &Settings::width, 64, 16384},
      {"height", "H", "window height", &Settings::height, 64, 16384},
      {"frames", "N", "render N frames, then exit; 0 = until closed", &Settings::frames, 0, 100000000, kDesktopOnly},
      {"dt", "SECONDS", "fixed simulated time per frame, simulated in full; 0 = real time", &Settings::fixedDt, 0, 1},
      {"screenshot", "FILE.png", "write the last frame as PNG", &Settings::screenshotPath, 0, 0, kDesktopOnly},
      {"screenshot-dir", "DIR", "write every frame as DIR/frame-NNNNNN.png (N from 1)", &Settings::screenshotDir, 0, 0,
       kDesktopOnly},
      {"stats", "FILE.json", "write frame statistics as JSON at exit", &Settings::statsPath, 0, 0, kDesktopOnly},
      {"script", "FILE", "play a timed input script", &Settings::scriptPath, 0, 0, kDesktopOnly},
      {"record", "FILE", "write the run's flight, replayable with --replay, to FILE at exit", &Settings::recordPath, 0, 0, kDesktopOnly},
      {"replay", "FILE", "fly a recorded flight again, in its own world (the page: a shared link's #replay=)", &Settings::replayPath},
      {"shader-dir", "DIR", "load shaders from DIR instead of the built-in copies", &Settings::shaderDir, 0, 0, kDesktopOnly},
      {"pos", "X,Y,Z", "start position in metres", &Settings::startPosition, 0, kMaxCoordinate},
      {"heading", "DEG", "start heading in degrees (0 = east, 90 = south)", &Settings::headingDegrees, -360, 360},
      {"runway-start", "on|off", "without --pos: start lined up on the runway of the airfield nearest the origin (as the map's click does); off: in the air",
       &Settings::runwayStart},
      {"start-panel", "auto|on|off",
       "without --pos: open on the start panel (fly, pick a place on the map, settings), which any key or a click on the view "
       "dismisses; auto: not in a --frames run",
       &Settings::startPanel},
      {"time", "HOURS", "time of day (the sun sets at 18, the dusk lasts to 19:40)", &Settings::timeOfDay, 0, 24, kPersisted},
      {"moon", "DAYS", "the moon's age: days since the new moon (7.4 a half moon, 14.8 full)", &Settings::moonAge, 0, 29.5,
       kPersisted},
      {"view", "METRES", "view distance; at most " + formatNumber(kMaxViewMetres) + " with --lod off", &Settings::viewDistance, kMinViewMetres,
       kMaxLodViewMetres, kPersisted, viewFromTiles},
      {"lod", "on|off", "quadtree level of detail, for views beyond " + formatNumber(kMaxViewMetres) + " m", &Settings::lod, 0, 0,
       kPersisted},
      {"air", "MODEL",
       "the air: scattering (a physically based sky and aerial perspective) or fog (the original design's linear fog)",
       &Settings::air, 0, 0, kPersisted},
      {"shadows", "QUALITY",
       "the sun's shadows: off, low (3 cascades of 1024^2), high (4 of 2048^2, softer edges) or auto (high on the desktop, "
       "low in the page)",
       &Settings::shadows, 0, 0, kPersisted},
      {"trees", "QUALITY",
       "the forests: off, low (" + bandsText(TreeQuality::Low) + "), high (" + bandsText(TreeQuality::High) +
           ") or auto (none in classic; high on the desktop, low in the page)",
       &Settings::trees, 0, 0, kPersisted},
      {"fog-start", "METRES", "fog start distance (--air fog); 0 = follow the view distance", &Settings::fogStart, 0, 100000, kPersisted},
      {"fog-end", "METRES", "fog end distance (--air fog); 0 = follow the view distance", &Settings::fogEnd, 0, 100000, kPersisted},
      {"mouse", "MRAD", "mouse sensitivity in milliradians per pixel", &Settings::mouseSensitivity, 0.5, 10, kPersisted},
      {"invert-pitch", "on|off", "mouse forward and the Up arrow = nose up (off: nose down, as a stick)", &Settings::invertPitch, 0, 0,
       kPersisted},
      {"flight", "MODEL", "how it flies: classic (the original design's arcade model) or aero (gravity, lift, stalls)",
       &Settings::flight, 0, 0, kPersisted},
      {"assist", "on|off", "aero: released controls level the wings and hold the flight path", &Settings::assist, 0, 0,
       kPersisted},
      {"wireframe", "on|off", "draw the terrain as lines, where GL has it", &Settings::wireframe, 0, 0, kPersisted},
      {"msaa", "on|off", "4x multisample anti-aliasing", &Settings::msaa, 0, 0, kPersisted},
      {"detail", "on|off", "procedural close-up detail on the ground (continents); off for slow GPUs", &Settings::detail, 0,
       0, kPersisted},
      {"volume", "0-100", "the sound's loudness (M mutes); automation runs (--frames) are silent unless it is given",
       &Settings::volume, 0, 100, kPersisted},
      {"audio-out", "FILE.wav",
       "write the flight's sound as a 16-bit 48 kHz stereo WAV, made in step with the simulation (no sound card needed)",
       &Settings::audioOutPath, 0, 0, kDesktopOnly},
      {"hud", "on|off", "show the HUD", &Settings::hud},
      {"hud-layout", "LAYOUT", "auto (compact on small views, pilot elsewhere), pilot, full (with the developer's figures), compact or hidden (H cycles)", &Settings::hudLayout, 0, 0,
       kPersisted},
      {"paused", "on|off", "start paused (P resumes)", &Settings::startPaused},
      {"settings", "FILE", "read and save settings in FILE (default: the user's config folder)", &Settings::settingsPath,
       0, 0, kDesktopOnly},
      {"export-heightmap", "FILE.png",
       "write the heights of --export-area as a 16-bit greyscale PNG and FILE.json beside it, then exit (no window)",
       &Settings::exportHeightmapPath, 0, 0, kDesktopOnly},
      {"export-area", "X,Z,SIZE", "the square --export-heightmap writes: from (X, Z) to (X + SIZE, Z + SIZE) metres",
       &Settings::exportArea, 0, kMaxCoordinate, kDesktopOnly},
      {"export-cell", "METRES",
       "metres between --export-heightmap's samples; the heights hold the octaves the level of detail draws on a grid that fine",
       &Settings::exportCell, 0, 1000000, kDesktopOnly},
  };
  return table;
}

// The type of the field a member pointer names.
template <typename M>
struct FieldOf;
template <typename T>
struct FieldOf<T Settings::*> {
  using type = T;
};
template <typename M>
using FieldType = typename FieldOf<M>::type;

const Option* findOption(const std::string& name) {
  for (const Option& o : options()) {
    if (name == o.name) return &o;
  }
  return nullptr;
}

// ---- Values ---------------------------------------------------------------------------------

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool parseDouble(const std::string& s, double& out) { return parseNumber(s, out); }

// Decimal digits after an optional sign: no spaces, no hexadecimal (the numbers' one rule, as
// parseNumber's).
bool parseInteger(const std::string& s, long long& out) {
  const std::size_t digits = s.find_first_not_of("+-") == 1 ? 1 : 0;
  if (s.size() <= digits || s.find_first_not_of("0123456789", digits) != std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno != 0 || end != s.c_str() + s.size()) return false;
  out = v;
  return true;
}

bool parseBool(const std::string& s, bool& out) {
  if (s == "1" || s == "on" || s == "true" || s == "yes") return out = true, true;
  if (s == "0" || s == "off" || s == "false" || s == "no") return out = false, true;
  return false;
}

std::string rangeText(const Option& o) { return formatNumber(o.lo) + ".." + formatNumber(o.hi); }

// The named choices (presets): each enum's table of values and names (core/config/named.h).
constexpr const auto& choices(TerrainPreset) { return kTerrainPresets; }
constexpr const auto& choices(FlightPreset) { return kFlightPresets; }
constexpr const auto& choices(HudLayout) { return kHudLayouts; }
constexpr const auto& choices(AirPreset) { return kAirPresets; }
constexpr const auto& choices(ShadowQuality) { return kShadowQualities; }
constexpr const auto& choices(TreeQuality) { return kTreeQualities; }
constexpr const auto& choices(StartPanelMode) { return kStartPanelModes; }
template <class T>
const char* presetName(T p) { return nameIn(choices(T{}), p); }
template <class T>
constexpr bool kIsPreset =
    std::is_same_v<T, TerrainPreset> || std::is_same_v<T, FlightPreset> || std::is_same_v<T, HudLayout> ||
    std::is_same_v<T, AirPreset> || std::is_same_v<T, ShadowQuality> || std::is_same_v<T, TreeQuality> ||
    std::is_same_v<T, StartPanelMode>;

// The choice a name means; false (and `out` unchanged) for a name that is none.
template <class T>
bool parsePreset(const std::string& name, T& out) { return valueIn(choices(T{}), name, out); }

template <class T>
std::string presetNames() {  // "classic or continents"
  std::string names;
  for (const auto& choice : choices(T{})) names += (names.empty() ? "" : " or ") + std::string(choice.name);
  return names;
}

// Applies `value` to the option's field; returns what is expected when the value is bad. An older
// version's numbers keep their meaning in settings files and the page's links (lenient), not in
// flags typed now (strict), which take only what --help says.
std::string applyValue(const Option& o, const std::string& value, Settings& s, ParseMode mode) {
  return std::visit(
      [&](auto member) -> std::string {
        using T = FieldType<decltype(member)>;
        if constexpr (std::is_same_v<T, bool>) {
          return parseBool(value, s.*member) ? std::string() : "on or off";
        } else if constexpr (kIsPreset<T>) {
          return parsePreset(value, s.*member) ? std::string() : presetNames<T>();
        } else if constexpr (std::is_integral_v<T>) {
          long long x;
          if (!parseInteger(value, x) || x < o.lo || x > o.hi) return "an integer " + rangeText(o);
          s.*member = static_cast<T>(x);
          return {};
        } else if constexpr (std::is_same_v<T, double>) {
          double x;
          if (!parseDouble(value, x)) return "a number " + rangeText(o);
          if (o.fromOlder && mode == ParseMode::Lenient) x = o.fromOlder(x);
          if (x < o.lo || x > o.hi) return "a number " + rangeText(o);
          s.*member = x;
          return {};
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (value.empty()) return std::string(o.valueHint) == "DIR" ? "a folder" : "a file name";
          s.*member = value;
          return {};
        } else {  // a position or an area: three numbers, named by the value hint
          const std::string expected = "three numbers " + std::string(o.valueHint) + " within " + formatNumber(o.hi) + " m";
          double c[3];
          std::size_t start = 0;
          for (int i = 0; i < 3; ++i) {
            const std::size_t comma = value.find(',', start);
            const bool last = i == 2;
            if (last != (comma == std::string::npos)) return expected;
            const std::string part = value.substr(start, last ? std::string::npos : comma - start);
            if (!parseDouble(part, c[i]) || std::fabs(c[i]) > o.hi) return expected;
            start = comma + 1;
          }
          if (member == &Settings::startPosition && c[1] > kMaxStartHeight) {
            return "a height Y of at most " + formatNumber(kMaxStartHeight) + " m (where the air still carries a wing)";
          }
          s.*member = glm::dvec3(c[0], c[1], c[2]);
          return {};
        }
      },
      o.field);
}

// The option's value as the settings file writes it (persisted options are never positions).
std::string formatValue(const Option& o, const Settings& s) {
  return std::visit(
      [&](auto member) -> std::string {
        using T = FieldType<decltype(member)>;
        if constexpr (std::is_same_v<T, bool>) {
          return s.*member ? "on" : "off";
        } else if constexpr (kIsPreset<T>) {
          return presetName(s.*member);
        } else if constexpr (std::is_integral_v<T>) {
          return std::to_string(s.*member);
        } else if constexpr (std::is_same_v<T, double>) {
          return formatNumber(s.*member);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return s.*member;
        } else {
          const auto& p = s.*member;
          return p ? formatNumber(p->x) + "," + formatNumber(p->y) + "," + formatNumber(p->z) : std::string();
        }
      },
      o.field);
}

// An offending value quoted in a message, cut short: a message never echoes a megabyte.

}  // namespace

ParsedSettings parseSettings(const std::vector<std::string>& args, ParseMode mode, const Settings& base) {
  ParsedSettings out;
  out.settings = base;
  // Messages name the setting as the person wrote it: a flag on the desktop, a URL parameter
  // or settings-file name in the page.
  const auto called = [&](const std::string& name) { return mode == ParseMode::Strict ? "--" + name : "'" + name + "'"; };
  const auto problem = [&](const std::string& text) {
    if (mode == ParseMode::Lenient) {
      out.warnings.push_back(text);
    } else if (out.error.empty()) {
      out.error = text;
    }
  };
  for (std::size_t i = 0; i < args.size() && out.error.empty(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      if (mode == ParseMode::Lenient) {
        problem(called("help") + " is for the desktop build; ignored");
      } else {
        out.helpRequested = true;
      }
      continue;
    }
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      problem("unexpected argument " + quote(arg));
      continue;
    }
    std::string name = arg.substr(2), value;
    bool hasValue = false;
    if (const std::size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
      hasValue = true;
    }
    if (name.empty()) {
      problem(std::string(mode == ParseMode::Strict ? "a flag" : "a setting") + " with no name (its value " +
              quote(value) + ")");
      continue;
    }
    const Option* opt = findOption(name);
    if (!opt) {
      problem(mode == ParseMode::Strict ? "unknown flag '--" + quote(name).substr(1)
                                        : "unknown setting " + quote(name));
      continue;
    }
    if (mode == ParseMode::Lenient && (opt->flags & kDesktopOnly)) {
      problem(called(name) + " is for the desktop build; ignored");
      if (!hasValue && i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) ++i;  // skip its value
      continue;
    }
    if (!hasValue) {
      // The next word is the value, unless it is the next flag (write --name=--x for that).
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) {
        problem(called(name) + " needs a value (" + opt->valueHint + ")");
        continue;
      }
      value = args[++i];
    }
    Settings candidate = out.settings;
    const std::string expected = applyValue(*opt, value, candidate, mode);
    if (expected.empty()) {
      out.settings = candidate;
      out.given.push_back(name);
    } else {
      problem("invalid value " + quote(value) + " for " + called(name) + " (expected " + expected + ")" +
              (mode == ParseMode::Lenient ? "; ignored, the setting keeps its value" : ""));
    }
  }
  return out;
}

std::string serializeSettings(const Settings& s) {
  std::string out = "# Skyscape settings (the names are the command-line flags)\n";
  for (const Option& o : options()) {
    if (o.flags & kPersisted) out += std::string(o.name) + "=" + formatValue(o, s) + "\n";
  }
  return out;
}

std::string updateSettingsText(const std::string& text, const Settings& s) {
  if (text.empty()) return serializeSettings(s);
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  std::vector<bool> written(options().size(), false);
  std::string out;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t eol = std::min(text.find('\n', at), text.size());
    std::string line = text.substr(at, eol - at);
    at = eol + 1;
    const bool crlf = !line.empty() && line.back() == '\r';
    const std::string_view bom = out.empty() && line.rfind(kBom, 0) == 0 ? kBom : std::string_view();
    const std::string body = line.substr(bom.size(), line.size() - bom.size() - (crlf ? 1 : 0));
    const std::size_t eq = body.find('=');
    const Option* o = eq == std::string::npos || body[0] == '#' ? nullptr : findOption(body.substr(0, eq));
    if (o && (o->flags & kPersisted)) {  // the option's line, in its place, with its value now
      written[static_cast<std::size_t>(o - options().data())] = true;
      line = std::string(bom) + o->name + "=" + formatValue(*o, s) + (crlf ? "\r" : "");
    }
    out += line + "\n";  // comments, blank lines and keys this version does not know: as they were
  }
  for (std::size_t i = 0; i < options().size(); ++i) {
    const Option& o = options()[i];
    if ((o.flags & kPersisted) && !written[i]) out += std::string(o.name) + "=" + formatValue(o, s) + "\n";
  }
  return out;
}

ParsedSettings parseSettingsText(const std::string& text, const Settings& base) {
  ParsedSettings out;
  out.settings = base;
  const std::string_view all = text.rfind("\xEF\xBB\xBF", 0) == 0 ? std::string_view(text).substr(3) : text;  // a UTF-8 BOM is no name
  std::size_t at = 0;
  for (int number = 1; at < all.size(); ++number) {
    const std::size_t eol = std::min(all.find('\n', at), all.size());
    std::string line(all.substr(at, eol - at));
    at = eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::size_t eq = line.find('=');
    const Option* opt = eq == std::string::npos ? nullptr : findOption(line.substr(0, eq));
    const std::string where = "settings line " + std::to_string(number) + ": ";
    if (!opt || !(opt->flags & kPersisted)) {
      out.warnings.push_back(where + "ignored " + quote(line));
      continue;
    }
    const ParsedSettings one = parseSettings({"--" + line}, ParseMode::Lenient, out.settings);
    for (const std::string& w : one.warnings) out.warnings.push_back(where + w);
    out.settings = one.settings;
  }
  return out;
}

Settings withChangedSettings(const Settings& before, const Settings& after, Settings into) {
  for (const Option& o : options()) {
    if (!(o.flags & kPersisted)) continue;
    const std::string value = formatValue(o, after);
    if (value != formatValue(o, before)) applyValue(o, value, into, ParseMode::Strict);
  }
  return into;
}

Settings clampSettings(Settings s) {
  const Settings defaults;
  for (const Option& o : options()) {
    std::visit(
        [&](auto member) {
          using T = FieldType<decltype(member)>;
          if constexpr (std::is_same_v<T, double>) {
            double& v = s.*member;
            v = std::isfinite(v) ? std::fmin(std::fmax(v, o.lo), o.hi) : defaults.*member;
          } else if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
            T& v = s.*member;
            if (static_cast<double>(v) < o.lo) v = static_cast<T>(o.lo);
            if (static_cast<double>(v) > o.hi) v = static_cast<T>(o.hi);
          }
        },
        o.field);
  }
  s.viewDistance = std::fmin(s.viewDistance, maxViewMetres(s.lod));
  return s;
}

std::string viewLimitWarning(const Settings& s, ParseMode mode) {
  const double most = maxViewMetres(s.lod);
  if (!(s.viewDistance > most)) return {};
  const auto called = [&](const char* name) { return mode == ParseMode::Strict ? "--" + std::string(name) : "'" + std::string(name) + "'"; };
  return "a view of " + formatNumber(s.viewDistance) + " m needs " + called("lod") + " on; with it off the view is " +
         formatNumber(most) + " m";
}

namespace {
template <typename T>
SettingRange rangeOf(T Settings::*field) {
  for (const Option& o : options()) {
    if (const auto* member = std::get_if<T Settings::*>(&o.field); member && *member == field) return {o.lo, o.hi};
  }
  return {0.0, 0.0};
}
}  // namespace

SettingRange settingRange(double Settings::*field) { return rangeOf(field); }
SettingRange settingRange(int Settings::*field) { return rangeOf(field); }

SettingRange settingRange(double Settings::*field, const Settings& current) {
  SettingRange r = settingRange(field);
  if (field == &Settings::viewDistance) r.hi = std::fmin(r.hi, maxViewMetres(current.lod));
  return r;
}

bool showsStartPanel(const Settings& s) {
  if (s.startPanel == StartPanelMode::Off || !s.hud || s.startPosition || !s.replayPath.empty()) return false;
  return s.startPanel == StartPanelMode::On || s.frames == 0;
}

TreeQuality resolvedTrees(const Settings& s, TreeQuality hostAuto) {
  if (s.trees != TreeQuality::Auto) return s.trees;
  return s.terrain == TerrainPreset::Classic ? TreeQuality::Off : hostAuto;
}

ShadowQuality resolvedShadows(const Settings& s, ShadowQuality hostAuto) {
  return s.shadows == ShadowQuality::Auto ? hostAuto : s.shadows;
}

bool usesSavedSettings(const Settings& s) {
  return (s.frames == 0 && s.exportHeightmapPath.empty()) || !s.settingsPath.empty();
}

ParsedSettings setSetting(const std::string& name, const std::string& value, const Settings& base) {
  for (const Option& o : options()) {
    if (name == o.name && (o.flags & kPersisted) != 0) return parseSettings({"--" + name + "=" + value}, ParseMode::Strict, base);
  }
  ParsedSettings out;
  out.settings = base;
  out.error = "unknown setting " + quote(name) + " (expected one the settings panel has:";
  for (const Option& o : options()) {
    if ((o.flags & kPersisted) != 0) out.error += std::string(" ") + o.name;
  }
  out.error += ")";
  return out;
}

std::string settingsUsage() {
  const Settings defaults;
  std::string s = "usage: skyscape [options]\n";
  for (const Option& o : options()) {
    std::string lhs = std::string("  --") + o.name + " " + o.valueHint;
    if (lhs.size() < 26) lhs.resize(26, ' ');
    std::string help = o.help;
    if (o.hi > o.lo && !std::holds_alternative<std::optional<glm::dvec3> Settings::*>(o.field)) {
      help += " (" + rangeText(o) + ", default " + formatValue(o, defaults) + ")";
    } else if (std::holds_alternative<bool Settings::*>(o.field) || std::holds_alternative<TerrainPreset Settings::*>(o.field) ||
               std::holds_alternative<FlightPreset Settings::*>(o.field) || std::holds_alternative<HudLayout Settings::*>(o.field) ||
               std::holds_alternative<AirPreset Settings::*>(o.field) || std::holds_alternative<ShadowQuality Settings::*>(o.field) ||
               std::holds_alternative<TreeQuality Settings::*>(o.field) || std::holds_alternative<StartPanelMode Settings::*>(o.field)) {
      help += " (default " + formatValue(o, defaults) + ")";
    }
    s += lhs + " " + help + "\n";
  }
  s += "  --help                   show this help\n";
  return s;
}

}  // namespace sky
