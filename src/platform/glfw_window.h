// The GLFW window both targets share (desktop GLFW and Emscripten's GLFW emulation): window
// creation after the target's hints, key and mouse-button callbacks into the event queue,
// joysticks as a gamepad, and the ImGui platform backend. The target files add what differs.
#pragma once

#define GLFW_INCLUDE_NONE  // GL itself is the render layer's
#include <GLFW/glfw3.h>

#include "platform/platform.h"

namespace sky {

class GlfwWindow : public Window {
 public:
  ~GlfwWindow() override;

  std::vector<InputEvent> pollEvents() override;
  GamepadState gamepad() const override;
  void imguiInit() override;
  void imguiNewFrame() override;
  void imguiShutdown() override;
  void push(InputEvent event) { events_.push_back(event); }  // callbacks post, the app polls

 protected:
  // After the target's glfwInit() and window hints: creates the window and its context,
  // and routes keys and mouse buttons into the event queue. Null on failure.
  GLFWwindow* create(int width, int height, const std::string& title);
  static GlfwWindow* self(GLFWwindow* w) { return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w)); }

  GLFWwindow* window_ = nullptr;
  bool keysToTheApp_ = true;  // false while the host's text field has the keyboard (the page)

 private:
  std::vector<InputEvent> events_;
};

}  // namespace sky
