// Skyscape: open flight over an endless procedural world. Parses the settings (desktop flags
// or the page's URL parameters, through one parser), then hands the frame loop to the platform,
// or, for --export-heightmap, writes the heights and exits without opening a window.
#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/app.h"
#include "app/heightmap_export.h"
#include "app/replays.h"
#include "core/config/settings.h"
#include "core/input/input_script.h"
#include "core/io/file_read.h"
#include "platform/platform.h"

namespace {

// A script is input like a flag: a missing, unreadable, oversized or malformed one, or one that
// is no regular file (a FIFO, a device), is a usage error.
bool readScript(const std::string& path, std::vector<sky::ScriptEvent>& events, std::string& error) {
  constexpr std::size_t kMaxScriptBytes = std::size_t{16} << 20;  // far more than any script; /dev/zero is no script
  std::string text;
  if (!sky::readFile(path, "script file", kMaxScriptBytes, text, error)) return false;
  sky::ScriptParseResult result = sky::parseInputScript(text);
  if (!result.ok()) return error = path + ": " + result.error, false;
  events = std::move(result.events);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // Lives until the process ends: in the browser the loop outlives main's stack frame.
  static sky::Platform platform = sky::createPlatform();
  sky::Host& host = *platform.host;
  const std::vector<std::string> args(argv + 1, argv + argc);
  const sky::ParsedSettings parsed = sky::parseSettings(args, host.argumentMode());
  if (parsed.helpRequested) {
    std::fputs(sky::settingsUsage().c_str(), stdout);
    return 0;
  }
  if (!parsed.ok()) {
    std::fprintf(stderr, "skyscape: %s\n%s", parsed.error.c_str(), sky::settingsUsage().c_str());
    return 2;
  }
  if (parsed.settings.exportArea && parsed.settings.exportHeightmapPath.empty()) {
    std::fprintf(stderr, "skyscape: --export-area is for --export-heightmap FILE.png\n");
    return 2;
  }

  std::vector<sky::ScriptEvent> script;
  std::string error;
  if (!parsed.settings.scriptPath.empty() && !readScript(parsed.settings.scriptPath, script, error)) {
    std::fprintf(stderr, "skyscape: %s\n", error.c_str());
    return 2;
  }

  // Saved settings sit under the command line (which wins).
  std::vector<std::string> warnings = parsed.warnings;
  sky::Settings settings = parsed.settings, stored;
  std::string storedText;
  if (sky::usesSavedSettings(settings)) {
    const std::string text = storedText = host.loadSettings(settings.settingsPath);
    if (!text.empty()) {
      const sky::ParsedSettings saved = sky::parseSettingsText(text);
      warnings.insert(warnings.end(), saved.warnings.begin(), saved.warnings.end());
      stored = saved.settings;
      settings = sky::parseSettings(args, host.argumentMode(), stored).settings;
    }
  }
  settings.volumeGiven = std::find(parsed.given.begin(), parsed.given.end(), "volume") != parsed.given.end();
  if (const std::string w = sky::viewLimitWarning(settings, host.argumentMode()); !w.empty()) warnings.push_back(w);
  // A recording to fly again (--replay's file, or the page's link): its world becomes this
  // run's. A bad one is a usage error on the desktop; the page says so and flies as it would have.
  std::optional<sky::Recording> replay;
  const std::vector<std::uint8_t> linked = host.linkedFlight();
  if (!settings.replayPath.empty() || !linked.empty()) {
    sky::Recording recording;
    const bool read = linked.empty() ? sky::readRecording(settings.replayPath, recording, error)
                                     : sky::parseLinkedRecording(linked, recording, error);
    if (read) {
      sky::settingsForReplay(recording.world, settings);
      replay = std::move(recording);
    } else if (host.argumentMode() == sky::ParseMode::Strict) {
      std::fprintf(stderr, "skyscape: %s\n", error.c_str());
      return 2;
    } else {
      warnings.push_back("The flight could not be replayed: " + error);
    }
  }
  for (const std::string& w : warnings) host.warn(w);
#ifndef __EMSCRIPTEN__  // the page writes no files (its flag is the desktop's): the export's code stays out of its download
  if (!settings.exportHeightmapPath.empty()) return sky::exportHeightmap(settings, host);  // no window, no App
#endif
  static sky::App app(*platform.window, host, settings, {stored, storedText}, std::move(script), std::move(replay));
  if (!app.init(error)) {
    host.fatal(error);
    return 1;
  }
  platform.window->run([] { return app.frame(); });
  app.close();  // the desktop's window was closed (the browser's loop never returns)
  return app.exitCode();
}
