#include "core/settings.h"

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
  const char* valueHint;  // nullptr: a flag without value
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
           if (last != (comma == std::string::npos)) return "three numbers X,Y,Z";
           const std::string part = v.substr(start, last ? std::string::npos : comma - start);
           if (!parseDouble(part, c[i]) || std::fabs(c[i]) > 1e12) return "three numbers X,Y,Z";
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
      {"msaa", "on|off", "4x multisample anti-aliasing",
       [](const std::string& v, Settings& s) -> std::string {
         return parseBool(v, s.msaa) ? std::string() : "on or off";
       }},
      {"hud", "on|off", "show the HUD",
       [](const std::string& v, Settings& s) -> std::string {
         return parseBool(v, s.hud) ? std::string() : "on or off";
       }},
  };
  return table;
}

}  // namespace

ParsedSettings parseSettings(const std::vector<std::string>& args, ParseMode mode) {
  ParsedSettings out;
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
      out.helpRequested = true;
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
    if (!hasValue) {
      if (i + 1 >= args.size()) {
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
