// The thin platform layer, in two parts: the Window (the GL context, input events, the main
// loop, time: used every frame) and the Host (what only the host can do: messages a person
// sees, saved settings, images, and the page's hooks). One file per target makes both:
// platform_desktop.cpp (GLFW + GL 3.3 core) and platform_web.cpp (Emscripten's GLFW +
// WebGL2), over the GLFW window they share (glfw_window.h). Above this layer only
// render/gl.h knows the target (GL or GLES, as feature macros).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "core/config/settings.h"  // ParseMode
#include "core/input/gamepad.h"
#include "core/input/keys.h"
#include "core/sky/shadow_cascades.h"  // ShadowQuality
#include "core/terrain/tree.h"         // TreeQuality

namespace sky {

struct InputEvent {
  enum class Type {
    KeyDown, KeyUp,
    MouseButtonDown,  // button 0 = left
    FocusLost,        // release every key a person holds: the window or tab lost focus
    Hidden, Visible,  // page/tab visibility or window iconified
    ContextLost, ContextRestored,
  };
  Type type;
  Key key = Key::Unknown;
  int button = 0;
};

struct WindowConfig {
  int width = 1280, height = 720;  // desktop window size (the page fills its browser window)
  bool msaa = true;
  std::string title = "Skyscape";
};

class Window {
 public:
  virtual ~Window() = default;

  virtual bool open(const WindowConfig& config, std::string& error) = 0;
  // Calls `frame` until it returns false (desktop) or forever (the browser owns the loop).
  virtual void run(const std::function<bool()>& frame) = 0;

  virtual double seconds() const = 0;                // monotonic
  virtual glm::ivec2 framebufferSize() const = 0;    // pixels; may be 0 x 0 when minimised
  virtual float uiScale() const = 0;                 // HUD scale (devicePixelRatio on the web)
  virtual std::vector<InputEvent> pollEvents() = 0;  // events since the last call
  virtual glm::dvec2 mouseDelta() = 0;               // pixels moved since the last call
  virtual bool mouseCaptured() const = 0;
  virtual void setMouseCaptured(bool captured) = 0;  // pointer lock / disabled cursor
  virtual GamepadState gamepad() const = 0;          // a pad, or the page's touch controls
  virtual void present() = 0;

  // The ImGui platform backend (the GL backend is the render layer's).
  virtual void imguiInit() = 0;
  virtual void imguiNewFrame() = 0;
  virtual void imguiShutdown() = 0;
};

// An image written a row at a time, top row first, so a large one is never whole in memory.
// The file is whole only once finish() returns true; a writer dropped before that removes it.
class ImageRowWriter {
 public:
  virtual ~ImageRowWriter() = default;
  // False, with `error` set (the path and why), when the row could not be written.
  virtual bool writeRow(const std::vector<std::uint16_t>& samples, std::string& error) = 0;
  virtual bool finish(std::string& error) = 0;
};

// What a target's host can do beyond the common services; the app asks before it uses one.
struct HostCapabilities {
  bool statsExport = false;     // publishStats() reaches someone (the page's Module.skyscapeStats())
  bool runtimeScripts = false;  // scripts can arrive while running (Module.skyscapeRunScript(text))
  bool touchScreen = false;     // fingers, not a mouse, point (the page on a phone or tablet)
  float topRightInset = 0.0f;   // interface units the page's own buttons take at the top right
  ShadowQuality autoShadows = ShadowQuality::High;  // what --shadows auto draws here
  TreeQuality autoTrees = TreeQuality::High;        // what --trees auto draws here (in continents)
  bool backgroundBakes = false;  // the air's tables may be baked on a thread of their own
  bool shareFlights = false;     // shareFlight() makes a link of a recorded flight (the page)
};

class Host {
 public:
  virtual ~Host() = default;

  virtual HostCapabilities capabilities() const = 0;
  // Desktop flags are strict (a bad one is an error); URL parameters are lenient (warn, default).
  virtual ParseMode argumentMode() const = 0;
  virtual int workerThreads() const = 0;  // background threads for terrain; 0 = time-slice

  virtual void warn(const std::string& message) = 0;   // seen by the person, and logged
  virtual void fatal(const std::string& message) = 0;  // shown before the app stops
  virtual void firstFrameShown() = 0;                  // the page hides its loading screen
  // The step of the start about to run, in words (the app runs one a frame), and the share of
  // the start done before it: the page's loading screen shows them.
  virtual void startingStep(const char* /*running*/, float /*done*/) {}

  // Persisted settings text: a file (`path`, or the user's config folder when empty) on the
  // desktop, the browser's localStorage in the page. Empty when there is none.
  virtual std::string loadSettings(const std::string& path) = 0;
  // False, with `error` set and the stored settings left as they were, when it failed.
  virtual bool storeSettings(const std::string& path, const std::string& text, std::string& error) = 0;
  // The landings kept between runs (core/report/landing_records.h), beside the settings: on the
  // desktop the file landings.txt in the settings' folder (NAME-landings.txt beside a --settings
  // NAME.ini), in the page its own localStorage entry. The same contract as the settings'.
  virtual std::string loadLandings(const std::string& settingsPath) = 0;
  virtual bool storeLandings(const std::string& settingsPath, const std::string& text, std::string& error) = 0;
  // Saves a recorded flight (core/sim/replay.h) as skyscape-flight-YYYYMMDD-HHMMSS.skyr: on the
  // desktop a file beside the screenshots, in the page a download. Returns where it went, or ""
  // and `error` set.
  virtual std::string saveFlight(const std::vector<std::uint8_t>& bytes, std::string& error) = 0;
  // A recorded flight the person opened as a link (the page's #replay=), to fly as --replay's
  // file would be; empty when there is none.
  virtual std::vector<std::uint8_t> linkedFlight() const { return {}; }
  // Only where capabilities() says so: a link that replays the flight (the page's, its fragment
  // the compressed recording), copied for the person, who is told (or why not).
  virtual void shareFlight(const std::vector<std::uint8_t>& /*bytes*/) {}
  // Saves an RGBA image (rows bottom-up, as GL reads them); returns where it went, or "" and
  // `error` set.
  virtual std::string saveImage(const std::string& suggestedName, int width, int height,
                                const std::vector<unsigned char>& rgba, std::string& error) = 0;
  // Starts a 16-bit greyscale PNG of width x height samples at `path` (the heightmap export; the
  // desktop's only: the page writes no files). Null, with `error` set, when it cannot be written.
  virtual std::unique_ptr<ImageRowWriter> createGreyPng16(const std::string& path, int width, int height,
                                                          std::string& error) = 0;

  // The signal that asked the program to stop (the desktop's SIGINT, Ctrl+C, or SIGTERM), once it
  // has come; 0 before, and always in the page. The app ends the run at its next frame as if it
  // were the last (--stats and --screenshot written), and exits 128 + the signal.
  virtual int stopSignal() const { return 0; }

  // Only where capabilities() says so.
  virtual void publishStats(const std::string& json) = 0;
  using ScriptHandler = std::function<std::string(const std::string& text)>;  // "" or the error
  virtual void setScriptHandler(ScriptHandler handler) = 0;
};

struct Platform {
  std::unique_ptr<Window> window;
  std::unique_ptr<Host> host;
};
Platform createPlatform();  // this target's window and host

}  // namespace sky
