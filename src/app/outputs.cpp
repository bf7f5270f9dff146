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

FrameOutputs writeFrameOutputs(Host& host, const Settings& settings, const glm::ivec2& fb, long long frame,
                               bool screenshotAsked, const std::function<std::string()>& statsJson) {
  FrameOutputs out;
  std::string error;
  if (!settings.screenshotDir.empty()) {  // every frame as drawn
    const std::string path = frameShotPath(settings.screenshotDir, frame);
    if (saveScreenshot(host, fb, path, error).empty()) {
      host.fatal("cannot write the frame: " + error);
      out.last = true;
      out.exitCode = 1;
      return out;
    }
  }
  if (screenshotAsked) {
    const std::string where = saveScreenshot(host, fb, "", error);
    out.message = where.empty() ? "Screenshot failed: " + error : "Screenshot: " + where;
  }
  const int stop = host.stopSignal();
  out.last = (settings.frames > 0 && frame >= settings.frames) || stop != 0;
  if (out.last) {
    out.exitCode = writeRunOutputs(host, fb, settings.screenshotPath, settings.statsPath, statsJson());
    if (stop != 0 && out.exitCode == 0) out.exitCode = 128 + stop;
  }
  return out;
}

int writeRunOutputs(Host& host, const glm::ivec2& fb, const std::string& screenshotPath, const std::string& statsPath,
                    const std::string& statsJson) {
  int code = 0;
  std::string error;
  if (!screenshotPath.empty()) {
    const std::string where = saveScreenshot(host, fb, screenshotPath, error);
    if (where.empty()) {
      host.fatal("cannot write the screenshot: " + error);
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
