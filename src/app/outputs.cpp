#include "app/outputs.h"

#include <cstdio>

#include "core/io/file_write.h"
#include "render/frame.h"

namespace sky {

std::string saveScreenshot(Host& host, const glm::ivec2& fb, const std::string& path, std::string& error) {
  if (fb.x <= 0 || fb.y <= 0) {
    error = "the window has no pixels (minimised)";
    return {};
  }
  return host.saveImage(path, fb.x, fb.y, readFrame(fb), error);
}

std::string frameShotPath(const std::string& dir, long long frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame-%06lld.png", frame);
  return dir + "/" + name;
}

int writeRunOutputs(Host& host, const glm::ivec2& fb, const std::string& screenshotPath, const std::string& statsPath,
                    const std::string& statsJson) {
  int code = 0;
  std::string error;
  if (!screenshotPath.empty()) {
    const std::string where = saveScreenshot(host, fb, screenshotPath, error);
    if (where.empty()) {
      host.fatal("cannot write screenshot '" + screenshotPath + "': " + error);
      code = 1;
    } else {
      std::printf("skyscape: screenshot written to %s\n", where.c_str());
    }
  }
  if (!statsPath.empty() && !writeFile(statsPath, statsJson + "\n", error)) {
    host.fatal("cannot write stats: " + error);
    code = 1;
  }
  return code;
}

}  // namespace sky
