// The ImGui HUD: instruments, performance, settings and the help overlay. It reads a snapshot
// of the world and edits the one settings struct; the app applies what changed.
#pragma once

#include <array>
#include <string>

#include <glm/vec3.hpp>

#include "core/config/settings.h"
#include "core/report/stats.h"

namespace sky {

struct HudView {
  double fps = 0, frameMs = 0;
  std::array<float, FrameTimer::kHistory> frameHistoryMs{};
  std::size_t tiles = 0, pendingTiles = 0;
  int drawCalls = 0;
  long long triangles = 0;
  glm::dvec3 position{0.0};
  long long tileX = 0, tileZ = 0;
  double airspeed = 0, altitude = 0, heightAboveGround = 0, heading = 0, verticalSpeed = 0;
  double throttle = 0;
  bool boost = false, crashed = false, paused = false, mouseCaptured = false;
  std::string renderer, message;  // message: e.g. where the last screenshot went
};

struct HudState {
  bool showHelp = false;
  bool wireframeAvailable = true;
};

// What the person asked for this frame.
struct HudActions {
  bool regenerate = false;    // seed changed
  bool viewChanged = false;   // view distance changed (the slider was let go)
  bool fogChanged = false;
  bool timeChanged = false;
  bool settingsChanged = false;  // an edit finished: save the settings
};

HudActions drawHud(const HudView& view, Settings& settings, HudState& state, float uiScale);

}  // namespace sky
