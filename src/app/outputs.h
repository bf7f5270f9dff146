// What a run leaves for tests and tools: screenshots (F12, --screenshot at the end, or every
// frame into --screenshot-dir) and the --stats JSON. A write that fails is said so, never reported as written.
#pragma once

#include <string>

#include <glm/vec2.hpp>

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

}  // namespace sky
