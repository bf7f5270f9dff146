#include "core/config/settings.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

namespace sky {

namespace {

bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parseInteger(const std::string& s, long long lo, long long hi, long long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno != 0 || end != s.c_str() + s.size() || v < lo || v > hi) return false;
  out = v;
  return true;
}

bool parseBool(const std::string& s, bool& out) {
  if (s == "1" || s == "on" || s == "true" || s == "yes") return out = true, true;
  if (s == "0" || s == "off" || s == "false" || s == "no") return out = false, true;
  return false;
}

struct Option {
  const char* name;
  const char* valueHint;  // what the value looks like, for usage and errors
  const char* help;
  // Applies the value; returns an explanation of what is expected when it is bad.
  std::function<std::string(const std::string&, Settings&)> apply;
};

std::string integerOption(const std::string& v, long long lo, long long hi, int& target) {
  long long x;
  if (!parseInteger(v, lo, hi, x)) return "an integer " + std::to_string(lo) + ".." + std::to_string(hi);
  target = static_cast<int>(x);
  return {};
}

std::string doubleOption(const std::string& v, double lo, double hi, double& target) {
  double x;
  if (!parseDouble(v, x) || x < lo || x > hi) {
    std::ostringstream s;
    s << "a number " << lo << ".." << hi;
    return s.str();
  }
  target = x;
  return {};
}

const std::vector<Option>& options() {
  static const std::vector<Option> table = {
      {"seed", "N", "world seed (0..4294967295)",
       [](const std::string& v, Settings& s) -> std::string {
         long long x;
         if (!parseInteger(v, 0, 4294967295LL, x)) return "an integer 0..4294967295";
         s.seed = static_cast<std::uint32_t>(x);
         return {};
       }},
      {"width", "W", "window width (64..16384)",
       [](const std::string& v, Settings& s) { return integerOption(v, 64, 16384, s.width); }},
      {"height", "H", "window height (64..16384)",
       [](const std::string& v, Settings& s) { return integerOption(v, 64, 16384, s.height); }},
      {"frames", "N", "render N frames, then exit (0 = until closed)",
       [](const std::string& v, Settings& s) { return integerOption(v, 0, 100000000, s.frames); }},
      {"dt", "SECONDS", "fixed simulated time per frame (0 = real time)",
       [](const std::string& v, Settings& s) { return doubleOption(v, 0.0, 1.0, s.fixedDt); }},
      {"screenshot", "FILE.png", "write the last frame as PNG",
       [](const std::string& v, Settings& s) -> std::string {
         if (v.empty()) return "a file name";
         s.screenshotPath = v;
         return {};
       }},
      {"stats", "FILE.json", "write frame statistics as JSON at exit",
       [](const std::string& v, Settings& s) -> std::string {
         if (v.empty()) return "a file name";
         s.statsPath = v;
         return {};
       }},
      {"script", "FILE", "play a timed input script",
       [](const std::string& v, Settings& s) -> std::string {
         if (v.empty()) return "a file name";
         s.scriptPath = v;
         return {};
       }},
      {"shader-dir", "DIR", "load shaders from DIR instead of the built-in copies",
       [](const std::string& v, Settings& s) -> std::string {
         if (v.empty()) return "a folder";
         s.shaderDir = v;
         return {};
       }},
      {"pos", "X,Y,Z", "start position in metres",
       [](const std::string& v, Settings& s) -> std::string {
         double c[3];
         std::size_t start = 0;
         for (int i = 0; i < 3; ++i) {
           const std::size_t comma = v.find(',', start);
           const bool last = i == 2;
           if (last != (comma == std::string::npos)) return "three numbers X,Y,Z within 1e10 m";
           const std::string part = v.substr(start, last ? std::string::npos : comma - start);
           // 1e10 m: lattice cells are hashed from 32 bits, which the finest octave reaches near 8.6e10 m.
           if (!parseDouble(part, c[i]) || std::fabs(c[i]) > 1e10) return "three numbers X,Y,Z within 1e10 m";
           start = comma + 1;
         }
         s.startPosition = glm::dvec3(c[0], c[1], c[2]);
         return {};
       }},
      {"heading", "DEG", "start heading in degrees (0 = east, 90 = south)",
       [](const std::string& v, Settings& s) { return doubleOption(v, -360.0, 360.0, s.headingDegrees); }},
      {"time", "HOURS", "time of day (0..24)",
       [](const std::string& v, Settings& s) { return doubleOption(v, 0.0, 24.0, s.timeOfDay); }},
      {"view", "TILES", "view distance in tiles (2..24)",
       [](const std::string& v, Settings& s) { return integerOption(v, 2, 24, s.viewDistanceTiles); }},
      {"fog-start", "METRES", "fog start distance (0 = follow the view distance)",
       [](const std::string& v, Settings& s) { return doubleOption(v, 0.0, 100000.0, s.fogStart); }},
      {"fog-end", "METRES", "fog end distance (0 = follow the view distance)",
       [](const std::string& v, Settings& s) { return doubleOption(v, 0.0, 100000.0, s.fogEnd); }},
      {"mouse", "MRAD", "mouse sensitivity in milliradians per pixel (0.5..10)",
       [](const std::string& v, Settings& s) { return doubleOption(v, 0.5, 10.0, s.mouseSensitivity); }},
      {"invert-pitch", "on|off", "mouse forward = nose up",
       [](const std::string& v, Settings& s) -> std::string {
         return parseBool(v, s.invertPitch) ? std::string() : "on or off";
       }},
      {"wireframe", "on|off", "draw the terrain as lines (desktop)",
       [](const std::string& v, Settings& s) -> std::string {
         return parseBool(v, s.wireframe) ? std::string() : "on or off";
       }},
      {"settings", "FILE", "read and save settings in FILE (default: the user's config folder)",
       [](const std::string& v, Settings& s) -> std::string {
         if (v.empty()) return "a file name";
         s.settingsPath = v;
         return {};
       }},
      {"msaa", "on|off", "4x multisample anti-aliasing",
       [](const std::string& v, Settings& s) -> std::string {
         return parseBool(v, s.msaa) ? std::string() : "on or off";
       }},
      {"paused", "on|off", "start paused (P resumes)",
       [](const std::string& v, Settings& s) -> std::string {
         return parseBool(v, s.startPaused) ? std::string() : "on or off";
       }},
      {"hud", "on|off", "show the HUD",
       [](const std::string& v, Settings& s) -> std::string {
         return parseBool(v, s.hud) ? std::string() : "on or off";
       }},
  };
  return table;
}

}  // namespace

ParsedSettings parseSettings(const std::vector<std::string>& args, ParseMode mode, const Settings& base) {
  ParsedSettings out;
  out.settings = base;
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
        problem("--help is for the desktop build; ignored");
      } else {
        out.helpRequested = true;
      }
      continue;
    }
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      problem("unexpected argument '" + arg + "'");
      continue;
    }
    std::string name = arg.substr(2), value;
    bool hasValue = false;
    if (const std::size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
      hasValue = true;
    }
    const Option* opt = nullptr;
    for (const Option& o : options()) {
      if (name == o.name) opt = &o;
    }
    if (!opt) {
      problem("unknown flag '--" + name + "'");
      continue;
    }
    // The page has no files to read or write, and runs until closed.
    static const char* kDesktopOnly[] = {"screenshot", "stats", "script", "shader-dir", "settings", "frames"};
    bool desktopOnly = false;
    for (const char* d : kDesktopOnly) desktopOnly |= name == d;
    if (mode == ParseMode::Lenient && desktopOnly) {
      problem("--" + name + " is for the desktop build; ignored");
      if (!hasValue && i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) ++i;  // skip its value
      continue;
    }
    if (!hasValue) {
      // The next word is the value, unless it is the next flag (write --name=--x for that).
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) {
        problem("--" + name + " needs a value (" + opt->valueHint + ")");
        continue;
      }
      value = args[++i];
    }
    Settings candidate = out.settings;
    const std::string expected = opt->apply(value, candidate);
    if (expected.empty()) {
      out.settings = candidate;
    } else {
      problem("invalid value '" + value + "' for --" + name + " (expected " + expected + ")" +
              (mode == ParseMode::Lenient ? "; using the default" : ""));
    }
  }
  return out;
}

std::string serializeSettings(const Settings& s) {
  std::ostringstream o;
  o.precision(17);
  const auto onOff = [](bool b) { return b ? "on" : "off"; };
  o << "# Skyscape settings (the names are the command-line flags)\n"
    << "seed=" << s.seed << "\n"
    << "view=" << s.viewDistanceTiles << "\n"
    << "time=" << s.timeOfDay << "\n"
    << "fog-start=" << s.fogStart << "\n"
    << "fog-end=" << s.fogEnd << "\n"
    << "mouse=" << s.mouseSensitivity << "\n"
    << "invert-pitch=" << onOff(s.invertPitch) << "\n"
    << "msaa=" << onOff(s.msaa) << "\n"
    << "wireframe=" << onOff(s.wireframe) << "\n";
  return o.str();
}

ParsedSettings parseSettingsText(const std::string& text, const Settings& base) {
  static const char* kPersisted[] = {"seed", "view", "time", "fog-start", "fog-end",
                                     "mouse", "invert-pitch", "msaa", "wireframe"};
  ParsedSettings out;
  out.settings = base;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::size_t eq = line.find('=');
    const std::string name = line.substr(0, eq);
    bool persisted = false;
    for (const char* k : kPersisted) persisted |= name == k;
    if (eq == std::string::npos || !persisted) {
      out.warnings.push_back("settings line " + std::to_string(number) + ": ignored '" + line + "'");
      continue;
    }
    ParsedSettings one = parseSettings({"--" + line}, ParseMode::Lenient, out.settings);
    for (const std::string& w : one.warnings) out.warnings.push_back("settings line " + std::to_string(number) + ": " + w);
    out.settings = one.settings;
  }
  return out;
}

std::string settingsUsage() {
  std::ostringstream s;
  s << "usage: skyscape [options]\n";
  for (const Option& o : options()) {
    std::string lhs = std::string("  --") + o.name + " " + o.valueHint;
    if (lhs.size() < 26) lhs.resize(26, ' ');
    s << lhs << " " << o.help << "\n";
  }
  s << "  --help                   show this help\n";
  return s.str();
}

}  // namespace sky
