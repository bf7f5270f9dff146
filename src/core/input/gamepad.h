// A gamepad's state as the controls read it, already dead-zoned; all zero when none is
// connected. The platform layer fills it (GLFW joysticks, the page's touch controls).
#pragma once

namespace sky {

struct GamepadState {
  bool connected = false;
  float leftX = 0, leftY = 0, rightX = 0, rightY = 0;  // -1..1, y up positive
  float leftTrigger = 0, rightTrigger = 0;             // 0..1
  bool boost = false;
  float lever = -1;  // a throttle lever's position (the page's slider), 0..1; < 0: none (the triggers move it)
};

}  // namespace sky
