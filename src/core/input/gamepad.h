// A gamepad's state as the controls read it, already dead-zoned; all zero when none is
// connected. The platform layer fills it (GLFW joysticks, the page's touch controls).
#pragma once

#include <cmath>

namespace sky {

// A thumb stick's travel (the page's touch stick) as the controls take it, radially: nothing
// within kStickDeadZone of the centre (a resting thumb's wobble), then from 0 to 1 over the rest
// of the travel along a curve gentle near the centre and full at the end (kStickLinear of it
// linear, the rest cubic): a modest drag is a modest command, and the whole travel is usable.
constexpr float kStickDeadZone = 0.1f, kStickLinear = 0.25f;
inline void stickResponse(float& x, float& y) {
  const float r = std::sqrt(x * x + y * y);
  if (!(r > kStickDeadZone)) {  // NaN too
    x = y = 0.0f;
    return;
  }
  const float t = std::fmin((r - kStickDeadZone) / (1.0f - kStickDeadZone), 1.0f);
  const float scale = t * (kStickLinear + (1.0f - kStickLinear) * t * t) / r;
  x *= scale;
  y *= scale;
}

struct GamepadState {
  bool connected = false;
  float leftX = 0, leftY = 0, rightX = 0, rightY = 0;  // -1..1, y up positive
  float leftTrigger = 0, rightTrigger = 0;             // 0..1
  bool boost = false;
  float lever = -1;  // a throttle lever's position (the page's slider), 0..1; < 0: none (the triggers move it)
};

}  // namespace sky
