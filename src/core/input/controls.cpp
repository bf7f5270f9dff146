#include "core/input/controls.h"

#include <algorithm>

namespace sky {

bool Controls::isDown(Action action) const {
  for (int k = 0; k < kKeyCount; ++k) {
    if ((person_[k] || script_[k]) && actionFor(static_cast<Key>(k)) == action) return true;
  }
  return false;
}

void Controls::addMouse(const glm::dvec2& pixels, double radiansPerPixel, bool invertPitch, const FlightParams& params) {
  const double pitchSign = invertPitch ? 1.0 : -1.0;  // mouse up (dy < 0) = nose up
  pendingMouse_.x += pitchSign * pixels.y * radiansPerPixel;
  pendingMouse_.y += pixels.x * radiansPerPixel;
  // At most a quarter second of full-rate turning waits: a flick must not steer for seconds.
  pendingMouse_.x = std::clamp(pendingMouse_.x, -params.pitchRate * 0.25, params.pitchRate * 0.25);
  pendingMouse_.y = std::clamp(pendingMouse_.y, -params.rollRate * 0.25, params.rollRate * 0.25);
}

FlightInput Controls::forStep(const FlightInput& base, double step, const FlightParams& params) {
  FlightInput in = base;
  // The mouse's pending angle, as much of it as the full rate turns in this step.
  const double pitch = std::clamp(pendingMouse_.x / (params.pitchRate * step), -1.0, 1.0);
  const double roll = std::clamp(pendingMouse_.y / (params.rollRate * step), -1.0, 1.0);
  pendingMouse_ -= glm::dvec2(pitch * params.pitchRate * step, roll * params.rollRate * step);
  in.pitch = std::clamp(in.pitch + pitch, -1.0, 1.0);
  in.roll = std::clamp(in.roll + roll, -1.0, 1.0);
  return in;
}

FlightInput Controls::combine(const GamepadState& pad, const FlightInput& scripted) const {
  const auto axis = [&](Action plus, Action minus) { return (isDown(plus) ? 1.0 : 0.0) - (isDown(minus) ? 1.0 : 0.0); };
  const auto clamp1 = [](double v) { return std::clamp(v, -1.0, 1.0); };
  FlightInput in;
  in.throttle = clamp1(axis(Action::ThrottleUp, Action::ThrottleDown) + (pad.rightTrigger - pad.leftTrigger) +
                       scripted.throttle);
  in.yaw = clamp1(axis(Action::YawRight, Action::YawLeft) + pad.rightX + scripted.yaw);
  in.pitch = clamp1((invertPitch_ ? -1.0 : 1.0) * axis(Action::PitchUp, Action::PitchDown) + pad.leftY + scripted.pitch);
  in.roll = clamp1(axis(Action::RollRight, Action::RollLeft) + pad.leftX + scripted.roll);
  in.boost = isDown(Action::Boost) || pad.boost || scripted.boost;
  in.brakes = isDown(Action::Brakes) || scripted.brakes;
  in.lever = pad.lever >= 0.0f ? std::clamp(static_cast<double>(pad.lever), 0.0, 1.0) : scripted.lever;
  return in;
}

}  // namespace sky
