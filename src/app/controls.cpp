#include "app/controls.h"

#include <algorithm>

namespace sky {

FlightInput Controls::combine(const glm::dvec2& mouse, double frameDt, const GamepadState& pad,
                              const FlightParams& params, const Settings& settings,
                              const FlightInput& scripted) const {
  const auto axis = [&](Key plus, Key minus) { return (held(plus) ? 1.0 : 0.0) - (held(minus) ? 1.0 : 0.0); };
  FlightInput in;
  in.throttle = axis(Key::W, Key::S) + (pad.rightTrigger - pad.leftTrigger) + scripted.throttle;
  in.yaw = axis(Key::D, Key::A) + pad.rightX + scripted.yaw;
  in.pitch = axis(Key::Up, Key::Down) + pad.leftY + scripted.pitch;
  in.roll = axis(Key::E, Key::Q) + axis(Key::Right, Key::Left) + pad.leftX + scripted.roll;
  in.boost = held(Key::Shift) || pad.boost || scripted.boost;
  if (frameDt > 1e-6) {
    // Mouse: an angle this frame, expressed as a fraction of the full rate over the frame.
    const double pitchSign = settings.invertPitch ? 1.0 : -1.0;  // mouse up (dy < 0) = nose up
    const double radiansPerPixel = settings.mouseSensitivity / 1000.0;
    in.pitch += pitchSign * mouse.y * radiansPerPixel / (params.pitchRate * frameDt);
    in.roll += mouse.x * radiansPerPixel / (params.rollRate * frameDt);
  }
  const auto clamp1 = [](double v) { return std::clamp(v, -1.0, 1.0); };
  in.throttle = clamp1(in.throttle);
  in.yaw = clamp1(in.yaw);
  in.pitch = clamp1(in.pitch);
  in.roll = clamp1(in.roll);
  return in;
}

}  // namespace sky
