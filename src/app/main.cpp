// Skyscape: open flight over an endless procedural world. Parses the settings (desktop flags
// or the page's URL parameters, through one parser), then hands the frame loop to the platform.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/app.h"
#include "core/settings.h"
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

  // Lives until the process ends: in the browser, main returns while the loop goes on.
  static std::unique_ptr<sky::Platform> platform = sky::Platform::create();
  for (const std::string& w : parsed.warnings) platform->warn(w);
  static sky::App app(*platform, parsed.settings);
  std::string error;
  if (!app.init(error)) {
    platform->fatal(error);
    return 1;
  }
  platform->run([] { return app.frame(); });
  return app.exitCode();
}
