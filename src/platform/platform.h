// The thin platform layer: window + GL context, input events, the main loop, time, and the
// few things only the host can do (warnings a person sees, saving an image). One
// implementation per target: platform_desktop.cpp (GLFW + GL 3.3 core) and platform_web.cpp
// (Emscripten's GLFW + WebGL2). Nothing else in the code base knows which one it runs on.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "core/input/keys.h"
#include "core/config/settings.h"  // ParseMode

namespace sky {

struct InputEvent {
  enum class Type {
    KeyDown, KeyUp,
    MouseButtonDown,  // button 0 = left
    FocusLost,        // release every key: the window or tab lost focus
    Hidden, Visible,  // page/tab visibility or window iconified
    ContextLost, ContextRestored,
  };
  Type type;
  Key key = Key::Unknown;
  int button = 0;
};

struct PlatformConfig {
  std::string title = "Skyscape";
  int width = 1280, height = 720;  // desktop window size (the page fills its browser window)
  bool msaa = true;
};

// Gamepad state, already dead-zoned; all zero when none is connected.
struct GamepadState {
  bool connected = false;
  float leftX = 0, leftY = 0, rightX = 0, rightY = 0;  // -1..1, y up positive
  float leftTrigger = 0, rightTrigger = 0;             // 0..1
  bool boost = false;
};

class Platform {
 public:
  static std::unique_ptr<Platform> create();
  // Desktop flags are strict (a bad one is an error); URL parameters are lenient (warn, default).
  static ParseMode argumentMode();
  virtual ~Platform() = default;

  virtual bool init(const PlatformConfig& config, std::string& error) = 0;
  // Calls `frame` until it returns false (desktop) or forever (the browser owns the loop).
  virtual void run(const std::function<bool()>& frame) = 0;

  virtual double seconds() const = 0;                // monotonic
  virtual glm::ivec2 framebufferSize() const = 0;    // pixels; may be 0 x 0 when minimised
  virtual float uiScale() const = 0;                 // HUD scale (devicePixelRatio on the web)
  virtual std::vector<InputEvent> pollEvents() = 0;  // events since the last call
  virtual glm::dvec2 mouseDelta() = 0;               // pixels moved since the last call
  virtual bool mouseCaptured() const = 0;
  virtual void setMouseCaptured(bool captured) = 0;  // pointer lock / disabled cursor
  virtual GamepadState gamepad() const = 0;
  virtual void present() = 0;

  virtual void imguiInit() = 0;  // the ImGui platform backend (the GL backend is the render layer's)
  virtual void imguiNewFrame() = 0;
  virtual void imguiShutdown() = 0;

  virtual int workerThreads() const = 0;  // background threads for terrain; 0 = time-slice

  virtual void warn(const std::string& message) = 0;   // seen by the person, and logged
  virtual void fatal(const std::string& message) = 0;  // shown before the app stops
  virtual void firstFrameShown() = 0;
  virtual void publishStats(const std::string& json) = 0;  // for tests and curious users
  // Persisted settings text: a file (`path`, or the user's config folder when empty) on the
  // desktop, the browser's localStorage in the page. Empty when there is none.
  virtual std::string loadSettings(const std::string& path) = 0;
  // Where the host can hand over an input script at run time (the page's
  // Module.skyscapeRunScript(text)); the handler returns an error message or "".
  using ScriptHandler = std::function<std::string(const std::string& text)>;
  virtual void setScriptHandler(ScriptHandler handler) = 0;
  virtual void storeSettings(const std::string& path, const std::string& text) = 0;
  // Saves an RGBA image (rows bottom-up, as GL reads them); returns where it went.
  virtual std::string saveImage(const std::string& suggestedName, int width, int height,
                                const std::vector<unsigned char>& rgba) = 0;
};

}  // namespace sky
