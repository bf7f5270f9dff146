// Skyscape: open flight over an endless procedural world. Parses the settings (desktop flags
// or the page's URL parameters, through one parser), then hands the frame loop to the platform.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/app.h"
#include "core/input/input_script.h"
#include "core/config/settings.h"
#include "platform/platform.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const sky::ParsedSettings parsed = sky::parseSettings(args, sky::Platform::argumentMode());
  if (parsed.helpRequested) {
    std::fputs(sky::settingsUsage().c_str(), stdout);
    return 0;
  }
  if (!parsed.ok()) {
    std::fprintf(stderr, "skyscape: %s\n%s", parsed.error.c_str(), sky::settingsUsage().c_str());
    return 2;
  }

  // A script is input like a flag: a missing or malformed one is a usage error (exit 2).
  std::vector<sky::ScriptEvent> script;
  if (!parsed.settings.scriptPath.empty()) {
    const std::string& path = parsed.settings.scriptPath;
    std::ifstream in(path);
    if (!in) {
      std::fprintf(stderr, "skyscape: cannot read script file '%s': %s\n", path.c_str(), std::strerror(errno));
      return 2;
    }
    std::ostringstream text;
    text << in.rdbuf();
    sky::ScriptParseResult result = sky::parseInputScript(text.str());
    if (!result.ok()) {
      std::fprintf(stderr, "skyscape: %s: %s\n", path.c_str(), result.error.c_str());
      return 2;
    }
    script = std::move(result.events);
  }

  // Lives until the process ends: in the browser the loop outlives main's stack frame.
  static std::unique_ptr<sky::Platform> platform = sky::Platform::create();
  std::vector<std::string> warnings = parsed.warnings;
  sky::Settings settings = parsed.settings, stored;
  // Saved settings sit under the command line (which wins). Automation runs (--frames) read
  // none unless --settings names a file, so they behave the same on every machine.
  if (settings.frames == 0 || !settings.settingsPath.empty()) {
    const std::string text = platform->loadSettings(settings.settingsPath);
    if (!text.empty()) {
      const sky::ParsedSettings saved = sky::parseSettingsText(text);
      warnings.insert(warnings.end(), saved.warnings.begin(), saved.warnings.end());
      stored = saved.settings;
      settings = sky::parseSettings(args, sky::Platform::argumentMode(), stored).settings;
    }
  }
  for (const std::string& w : warnings) platform->warn(w);
  static sky::App app(*platform, settings, stored, std::move(script));
  std::string error;
  if (!app.init(error)) {
    platform->fatal(error);
    return 1;
  }
  platform->run([] { return app.frame(); });
  return app.exitCode();
}
