// Turns held keys, mouse motion and a gamepad into FlightInput. Mouse motion is an angle
// (radians per pixel), turned into a rate for the step, so it feels the same at any frame rate.
#pragma once

#include <array>

#include <glm/vec2.hpp>

#include "core/flight_model.h"
#include "core/settings.h"
#include "platform/platform.h"

namespace sky {

class Controls {
 public:
  void setKey(Key key, bool down) { held_[static_cast<int>(key)] = down; }
  bool held(Key key) const { return held_[static_cast<int>(key)]; }
  void releaseAll() { held_.fill(false); }

  // `mouse` = pixels moved this frame while captured; `frameDt` seconds; scripted axes in
  // [-1, 1] are added (a script drives the same inputs a person would).
  FlightInput combine(const glm::dvec2& mouse, double frameDt, const GamepadState& pad,
                      const FlightParams& params, const Settings& settings,
                      const FlightInput& scripted) const;

 private:
  std::array<bool, static_cast<int>(Key::F12) + 1> held_{};
};

}  // namespace sky
