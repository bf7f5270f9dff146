#include "platform/glfw_window.h"

#include <imgui_impl_glfw.h>

namespace sky {

namespace {

// This Emscripten's GLFW hands the scroll callback the browser's wheel deltas as they come
// (pixels, positive when scrolling down: a known, kept difference); GLFW's own are steps, positive
// up. Chromium scrolls 100 pixels a step.
#if defined(__EMSCRIPTEN__)
constexpr double kScrollStepsPerOffset = -0.01;
#else
constexpr double kScrollStepsPerOffset = 1.0;
#endif

Key keyFromGlfw(int key) {
  switch (key) {
    case GLFW_KEY_W: return Key::W;
    case GLFW_KEY_A: return Key::A;
    case GLFW_KEY_S: return Key::S;
    case GLFW_KEY_D: return Key::D;
    case GLFW_KEY_Q: return Key::Q;
    case GLFW_KEY_E: return Key::E;
    case GLFW_KEY_R: return Key::R;
    case GLFW_KEY_C: return Key::C;
    case GLFW_KEY_P: return Key::P;
    case GLFW_KEY_H: return Key::H;
    case GLFW_KEY_M: return Key::M;
    case GLFW_KEY_B: return Key::B;
    case GLFW_KEY_N: return Key::N;
    case GLFW_KEY_LEFT_SHIFT:
    case GLFW_KEY_RIGHT_SHIFT: return Key::Shift;
    case GLFW_KEY_SPACE: return Key::Space;
    case GLFW_KEY_UP: return Key::Up;
    case GLFW_KEY_DOWN: return Key::Down;
    case GLFW_KEY_LEFT: return Key::Left;
    case GLFW_KEY_RIGHT: return Key::Right;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    case GLFW_KEY_F1: return Key::F1;
    case GLFW_KEY_F11: return Key::F11;
    case GLFW_KEY_F12: return Key::F12;
    default: return Key::Unknown;
  }
}

}  // namespace

GlfwWindow::~GlfwWindow() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

GLFWwindow* GlfwWindow::create(int width, int height, const std::string& title) {
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) return nullptr;
  glfwMakeContextCurrent(window_);
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_REPEAT) return;
    if (action == GLFW_PRESS && !self(w)->keysToTheApp_) return;  // typed into a text field
    self(w)->push({action == GLFW_PRESS ? InputEvent::Type::KeyDown : InputEvent::Type::KeyUp, keyFromGlfw(key)});
  });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
    if (action == GLFW_PRESS) self(w)->push({InputEvent::Type::MouseButtonDown, Key::Unknown, button});
  });
  return window_;
}

std::vector<InputEvent> GlfwWindow::pollEvents() {
  glfwPollEvents();
  std::vector<InputEvent> out;
  out.swap(events_);
  return out;
}

// Joystick axes as a dead-zoned gamepad (GLFW 3.2-level joystick API: works on both targets;
// the layout is the common XInput/standard-gamepad one).
GamepadState GlfwWindow::gamepad() const {
  GamepadState g;
  if (!glfwJoystickPresent(GLFW_JOYSTICK_1)) return g;
  int axisCount = 0, buttonCount = 0;
  const float* axes = glfwGetJoystickAxes(GLFW_JOYSTICK_1, &axisCount);
  const unsigned char* buttons = glfwGetJoystickButtons(GLFW_JOYSTICK_1, &buttonCount);
  const auto dead = [](float v) {
    constexpr float kDeadZone = 0.15f;
    if (v > -kDeadZone && v < kDeadZone) return 0.0f;
    return (v - (v > 0 ? kDeadZone : -kDeadZone)) / (1.0f - kDeadZone);
  };
  const auto axis = [&](int i) { return i < axisCount && axes ? axes[i] : 0.0f; };
  g.connected = true;
  g.leftX = dead(axis(0));
  g.leftY = -dead(axis(1));
  g.rightX = dead(axis(2));
  g.rightY = -dead(axis(3));
  // Triggers rest at -1 on most pads; map to 0..1.
  g.leftTrigger = axisCount > 4 ? (axis(4) + 1.0f) * 0.5f : 0.0f;
  g.rightTrigger = axisCount > 5 ? (axis(5) + 1.0f) * 0.5f : 0.0f;
  g.boost = buttonCount > 0 && buttons && buttons[0] == GLFW_PRESS;
  return g;
}

void GlfwWindow::imguiInit() {
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  // In place of the backend's own (its shutdown puts back the one before it: none): the wheel in GLFW's steps.
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double x, double y) {
    ImGui_ImplGlfw_ScrollCallback(w, x * kScrollStepsPerOffset, y * kScrollStepsPerOffset);
  });
}
void GlfwWindow::imguiNewFrame() { ImGui_ImplGlfw_NewFrame(); }
void GlfwWindow::imguiShutdown() { ImGui_ImplGlfw_Shutdown(); }

}  // namespace sky
