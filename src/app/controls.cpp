#include "app/controls.h"

#include <algorithm>

namespace sky {

void Controls::addMouse(const glm::dvec2& pixels, const FlightParams& params, const Settings& settings) {
  const double pitchSign = settings.invertPitch ? 1.0 : -1.0;  // mouse up (dy < 0) = nose up
  const double radiansPerPixel = settings.mouseSensitivity / 1000.0;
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
  const auto axis = [&](Key plus, Key minus) { return (held(plus) ? 1.0 : 0.0) - (held(minus) ? 1.0 : 0.0); };
  FlightInput in;
  in.throttle = axis(Key::W, Key::S) + (pad.rightTrigger - pad.leftTrigger) + scripted.throttle;
  in.yaw = axis(Key::D, Key::A) + pad.rightX + scripted.yaw;
  in.pitch = axis(Key::Up, Key::Down) + pad.leftY + scripted.pitch;
  in.roll = axis(Key::E, Key::Q) + axis(Key::Right, Key::Left) + pad.leftX + scripted.roll;
  in.boost = held(Key::Shift) || pad.boost || scripted.boost;
  const auto clamp1 = [](double v) { return std::clamp(v, -1.0, 1.0); };
  in.throttle = clamp1(in.throttle);
  in.yaw = clamp1(in.yaw);
  in.pitch = clamp1(in.pitch);
  in.roll = clamp1(in.roll);
  return in;
}

}  // namespace sky
