// Turns held keys, mouse motion and a gamepad into FlightInput. Mouse motion is an angle
// (radians per pixel) that waits until the fixed steps have turned the plane by it, at most at
// the full rate: the same motion steers the same at any frame rate.
#pragma once

#include <array>

#include <glm/vec2.hpp>

#include "core/flight/flight_model.h"
#include "core/config/settings.h"
#include "platform/platform.h"

namespace sky {

class Controls {
 public:
  void setKey(Key key, bool down) { held_[static_cast<int>(key)] = down; }
  bool held(Key key) const { return held_[static_cast<int>(key)]; }
  void releaseAll() {  // focus lost: nothing stays held, no motion waits
    held_.fill(false);
    pendingMouse_ = glm::dvec2(0.0);
  }

  // Keys, gamepad and scripted axes (clamped to [-1, 1]).
  FlightInput combine(const GamepadState& pad, const FlightInput& scripted) const;
  // Mouse motion (pixels, while captured) to be turned.
  void addMouse(const glm::dvec2& pixels, const FlightParams& params, const Settings& settings);
  // `base` plus the part of the pending mouse angle that one fixed step of `step` s can turn.
  FlightInput forStep(const FlightInput& base, double step, const FlightParams& params);

 private:
  std::array<bool, kKeyCount> held_{};
  glm::dvec2 pendingMouse_{0.0};  // radians of pitch (x) and roll (y) still to turn
};

}  // namespace sky
