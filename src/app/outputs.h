// What a run leaves for tests and tools: screenshots (F12, --screenshot at the end, or every
// frame into --screenshot-dir) and the --stats JSON. A write that fails is said so, never reported as written.
#pragma once

#include <functional>
#include <string>

#include <glm/vec2.hpp>

#include "core/config/settings.h"
#include "platform/platform.h"

namespace sky {

// Reads the frame just drawn (before it is presented) and saves it; returns where it went,
// or "" with `error` set.
std::string saveScreenshot(Host& host, const glm::ivec2& framebuffer, const std::string& path, std::string& error);

// Where --screenshot-dir puts frame `frame` (from 1): DIR/frame-NNNNNN.png.
std::string frameShotPath(const std::string& dir, long long frame);

// At the end of a --frames run: --screenshot and --stats as the settings ask. Returns the exit
// code: 0, or 1 when an output could not be written (the host was told why).
int writeRunOutputs(Host& host, const glm::ivec2& framebuffer, const std::string& screenshotPath,
                    const std::string& statsPath, const std::string& statsJson);

// A frame's outputs, once it is drawn and before it is presented: --screenshot-dir's picture of
// it, an F12 screenshot (`screenshotAsked`), and on the run's last frame (its --frames count
// reached, or a stop signal: Ctrl+C) --screenshot and --stats.
struct FrameOutputs {
  bool last = false;     // the run ends after this frame
  int exitCode = 0;      // when it does: 0, 1 (an output could not be written), or 128 + the signal
  std::string message;   // for the HUD: where the F12 screenshot went, or why it failed
};
FrameOutputs writeFrameOutputs(Host& host, const Settings& settings, const glm::ivec2& framebuffer, long long frame,
                               bool screenshotAsked, const std::function<std::string()>& statsJson);

}  // namespace sky
