// Web platform: Emscripten's GLFW emulation with a WebGL2 context on <canvas id="canvas">.
// The browser owns the main loop; page hooks (loading screen, warnings, stats) live in
// web/index.html and are reached through Module.
#include <emscripten.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <imgui.h>

#include "platform/glfw_window.h"

// Page hooks: each is optional, so the module also runs in a bare page.
EM_JS(void, sky_js_warn, (const char* text), {
  const s = UTF8ToString(text);
  if (Module['skyscapeWarn']) Module['skyscapeWarn'](s); else console.warn(s);
});
EM_JS(void, sky_js_fatal, (const char* text), {
  const s = UTF8ToString(text);
  if (Module['skyscapeFatal']) Module['skyscapeFatal'](s); else console.error(s);
});
EM_JS(void, sky_js_starting_step, (const char* text, float done), {
  if (Module['skyscapeStartingStep']) Module['skyscapeStartingStep'](UTF8ToString(text), done);
});
EM_JS(void, sky_js_first_frame, (), {
  if (Module['skyscapeFirstFrame']) Module['skyscapeFirstFrame']();
});
// localStorage may be missing or throw (private modes, sandboxed frames): then nothing persists.
// The texts go with their lengths, so a NUL in them (a line the settings keep) is text, not its end.
// The page's stored texts: localStorage entries ('skyscape.settings', 'skyscape.landings').
EM_JS(char*, sky_js_load_item, (const char* key, int* length), {
  let text = null;
  try { text = window.localStorage.getItem(UTF8ToString(key)); } catch (e) {}
  if (!text) return 0;
  const size = lengthBytesUTF8(text) + 1;
  const ptr = _malloc(size);
  stringToUTF8(text, ptr, size);
  HEAP32[length >> 2] = size - 1;
  return ptr;
});
EM_JS(int, sky_js_store_item, (const char* key, const char* text, int length), {
  // slice, not subarray: the threaded page's memory is shared, which TextDecoder does not read.
  const s = new TextDecoder().decode(HEAPU8.slice(text, text + length));
  try { window.localStorage.setItem(UTF8ToString(key), s); return 1; } catch (e) { return 0; }
});
// Downloads a flight as skyscape-flight-YYYYMMDD-HHMMSS.skyr, in local time (the date made
// here, not by the C library's strftime, whose time zones cost the page's download).
EM_JS(void, sky_js_download_flight, (const unsigned char* bytes, int length), {
  const url = URL.createObjectURL(new Blob([HEAPU8.slice(bytes, bytes + length)], { type: 'application/octet-stream' }));
  const d = new Date();
  const two = (n) => String(n).padStart(2, '0');
  const a = document.createElement('a');
  a.href = url;
  a.download = `skyscape-flight-${d.getFullYear()}${two(d.getMonth() + 1)}${two(d.getDate())}-${two(d.getHours())}${two(d.getMinutes())}${two(d.getSeconds())}.skyr`;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
});
EM_JS(void, sky_js_share_flight, (const unsigned char* bytes, int length), {
  if (Module['skyscapeShareFlight']) Module['skyscapeShareFlight'](HEAPU8.slice(bytes, bytes + length));
});
EM_JS(void, sky_js_download_png, (const char* name, int width, int height, const unsigned char* rgba), {
  // Rows arrive bottom-up from glReadPixels: flip into a canvas, then download it as a PNG.
  const canvas = document.createElement('canvas');
  canvas.width = width; canvas.height = height;
  const ctx = canvas.getContext('2d');
  const image = ctx.createImageData(width, height);
  const row = width * 4;
  for (let y = 0; y < height; ++y) {
    image.data.set(HEAPU8.subarray(rgba + (height - 1 - y) * row, rgba + (height - y) * row), y * row);
  }
  ctx.putImageData(image, 0, 0);
  const a = document.createElement('a');
  a.download = UTF8ToString(name);
  a.href = canvas.toDataURL('image/png');
  a.click();
});

namespace sky {

namespace {

class WebWindow;
WebWindow* gWindow = nullptr;  // the one window, for C callbacks from the browser
class WebHost;
WebHost* gHost = nullptr;      // the one host, for the page's calls into the module
std::vector<std::uint8_t> gLinkedFlight;  // the flight of the link the page was opened with, handed over before main

class WebWindow final : public GlfwWindow {
 public:
  bool open(const WindowConfig& config, std::string& error) override {
    gWindow = this;
    if (!glfwInit()) {
      error = "cannot initialise the page's GLFW layer";
      return false;
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    glfwWindowHint(GLFW_SAMPLES, config.msaa ? 4 : 0);
    fitCanvas();
    if (!create(size_.x, size_.y, config.title)) {
      error = "this browser could not create a WebGL2 context";
      return false;
    }
    // Track the CSS size of the canvas and the devicePixelRatio.
    emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, false,
                                   [](int, const EmscriptenUiEvent*, void*) -> EM_BOOL {
                                     gWindow->resizePending_ = true;
                                     return EM_FALSE;
                                   });
    emscripten_set_blur_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, false,
                                 [](int, const EmscriptenFocusEvent*, void*) -> EM_BOOL {
                                   gWindow->push({InputEvent::Type::FocusLost});
                                   return EM_FALSE;
                                 });
    emscripten_set_visibilitychange_callback(nullptr, false,
                                             [](int, const EmscriptenVisibilityChangeEvent* e, void*) -> EM_BOOL {
                                               gWindow->push({e->hidden ? InputEvent::Type::Hidden : InputEvent::Type::Visible});
                                               return EM_FALSE;
                                             });
    emscripten_set_pointerlockchange_callback(EMSCRIPTEN_EVENT_TARGET_DOCUMENT, nullptr, false,
                                              [](int, const EmscriptenPointerlockChangeEvent* e, void*) -> EM_BOOL {
                                                gWindow->captured_ = e->isActive;
                                                return EM_FALSE;
                                              });
    emscripten_set_mousemove_callback("#canvas", nullptr, false,
                                      [](int, const EmscriptenMouseEvent* e, void*) -> EM_BOOL {
                                        if (gWindow->captured_) {
                                          gWindow->mouse_.x += e->movementX;
                                          gWindow->mouse_.y += e->movementY;
                                        }
                                        return EM_FALSE;
                                      });
    emscripten_set_webglcontextlost_callback("#canvas", nullptr, false,
                                             [](int, const void*, void*) -> EM_BOOL {
                                               gWindow->contextLost_ = true;
                                               gWindow->push({InputEvent::Type::ContextLost});
                                               return EM_TRUE;  // preventDefault: allows a restore
                                             });
    emscripten_set_webglcontextrestored_callback("#canvas", nullptr, false,
                                                 [](int, const void*, void*) -> EM_BOOL {
                                                   gWindow->contextLost_ = false;
                                                   gWindow->push({InputEvent::Type::ContextRestored});
                                                   return EM_FALSE;
                                                 });
    return true;
  }

  void run(const std::function<bool()>& frame) override {
    frame_ = frame;
    emscripten_set_main_loop([] {
      if (!gWindow->frame_()) emscripten_cancel_main_loop();
    }, 0, true);
  }

  double seconds() const override { return emscripten_get_now() / 1000.0; }
  glm::ivec2 framebufferSize() const override { return size_; }
  float uiScale() const override { return ratio_; }

  std::vector<InputEvent> pollEvents() override {
    // GLFW's window is never resized: this Emscripten's glfwSetWindowSize asks the browser for
    // fullscreen when the size equals the screen's and leaves it otherwise, which a browser
    // refuses outside a user gesture (and which undid the page's own fullscreen). The canvas is
    // sized here, and ImGui is told its size in imguiNewFrame. Not while the context is lost:
    // the threaded glue's resize reads the lost context's viewport (null), so it waits for the
    // restore.
    if (resizePending_ && !contextLost_) {
      resizePending_ = false;
      fitCanvas();
    }
    return GlfwWindow::pollEvents();
  }

  void imguiNewFrame() override {
    GlfwWindow::imguiNewFrame();
    // In drawing-buffer pixels, as the GLFW layer gives the mouse.
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(size_.x), static_cast<float>(size_.y));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  }

  glm::dvec2 mouseDelta() override {
    const glm::dvec2 d = mouse_;
    mouse_ = glm::dvec2(0.0);
    return d;
  }

  bool mouseCaptured() const override { return captured_; }
  void setMouseCaptured(bool captured) override {
    // The browser grants pointer lock only during a user gesture; the request is deferred to it.
    if (captured) {
      emscripten_request_pointerlock("#canvas", true);
    } else {
      emscripten_exit_pointerlock();
    }
  }

  // A connected gamepad wins; otherwise the page's on-screen touch controls act as one.
  GamepadState gamepad() const override {
    const GamepadState pad = GlfwWindow::gamepad();
    return pad.connected ? pad : touch_;
  }
  void setTouch(const GamepadState& touch) { touch_ = touch; }
  // While a text field of the page has focus its keys are no flight input; held keys let go.
  void setKeyboard(bool toTheApp) {
    if (keysToTheApp_ && !toTheApp) push({InputEvent::Type::FocusLost});
    keysToTheApp_ = toTheApp;
  }
  void present() override {}  // the browser presents when the frame callback returns

 private:
  // Canvas drawing buffer = CSS size x devicePixelRatio (capped at 2 for fill rate).
  void fitCanvas() {
    double cssW = 0, cssH = 0;
    emscripten_get_element_css_size("#canvas", &cssW, &cssH);
    ratio_ = static_cast<float>(std::min(emscripten_get_device_pixel_ratio(), 2.0));
    size_.x = std::max(1, static_cast<int>(std::lround(cssW * ratio_)));
    size_.y = std::max(1, static_cast<int>(std::lround(cssH * ratio_)));
    emscripten_set_canvas_element_size("#canvas", size_.x, size_.y);
  }

  std::function<bool()> frame_;
  glm::ivec2 size_{1, 1};
  float ratio_ = 1.0f;
  bool resizePending_ = false;
  bool contextLost_ = false;
  bool captured_ = false;
  glm::dvec2 mouse_{0.0};
  GamepadState touch_;
};

class WebHost final : public Host {
 public:
  WebHost() { gHost = this; }

  HostCapabilities capabilities() const override {
    HostCapabilities c;
    c.statsExport = true;
    c.runtimeScripts = true;
    c.backgroundBakes = SKYSCAPE_WEB_WORKERS > 0;  // the threaded page's pool has a worker for them
    c.shareFlights = true;
    c.autoShadows = ShadowQuality::Low;  // three small maps, one lookup: the page's frame budget
    c.autoTrees = TreeQuality::Low;      // fewer near meshes, nearer cards
    c.topRightInset = 190.0f;  // web/index.html's toolbar: four 36 px buttons, their gaps and margin
    c.touchScreen = EM_ASM_INT({ return matchMedia('(pointer: coarse)').matches || navigator.maxTouchPoints > 0 ? 1 : 0; }) != 0;
    return c;
  }
  ParseMode argumentMode() const override { return ParseMode::Lenient; }
  // The worker-thread build (skyscape-mt, loaded only in a cross-origin isolated page) has a
  // pool of SKYSCAPE_WEB_WORKERS (src/CMakeLists.txt); the other build time-slices terrain.
  int workerThreads() const override { return SKYSCAPE_WEB_WORKERS; }

  void warn(const std::string& message) override { sky_js_warn(message.c_str()); }
  void fatal(const std::string& message) override { sky_js_fatal(message.c_str()); }
  void firstFrameShown() override { sky_js_first_frame(); }
  void startingStep(const char* running, float done) override { sky_js_starting_step(running, done); }

  std::string loadSettings(const std::string&) override { return loadItem("skyscape.settings"); }
  bool storeSettings(const std::string&, const std::string& text, std::string& error) override {
    return storeItem("skyscape.settings", text, "settings", error);
  }
  std::string loadLandings(const std::string&) override { return loadItem("skyscape.landings"); }
  bool storeLandings(const std::string&, const std::string& text, std::string& error) override {
    return storeItem("skyscape.landings", text, "landings", error);
  }
  static std::string loadItem(const char* key) {
    int length = 0;
    char* text = sky_js_load_item(key, &length);
    if (!text) return {};
    std::string out(text, static_cast<std::size_t>(length));
    std::free(text);
    return out;
  }
  static bool storeItem(const char* key, const std::string& text, const char* what, std::string& error) {
    if (sky_js_store_item(key, text.data(), static_cast<int>(text.size()))) return true;
    error = std::string("this browser does not let the page keep ") + what + " (localStorage is unavailable or full)";
    return false;
  }

  std::vector<std::uint8_t> linkedFlight() const override { return gLinkedFlight; }
  void shareFlight(const std::vector<std::uint8_t>& bytes) override { sky_js_share_flight(bytes.data(), static_cast<int>(bytes.size())); }
  std::string saveFlight(const std::vector<std::uint8_t>& bytes, std::string&) override {
    sky_js_download_flight(bytes.data(), static_cast<int>(bytes.size()));
    return "downloaded";
  }

  std::string saveImage(const std::string& suggestedName, int width, int height,
                        const std::vector<unsigned char>& rgba, std::string&) override {
    const std::string name = suggestedName.empty() ? "skyscape.png" : suggestedName;
    sky_js_download_png(name.c_str(), width, height, rgba.data());
    return "downloaded " + name;
  }

  std::unique_ptr<ImageRowWriter> createGreyPng16(const std::string& path, int, int, std::string& error) override {
    error = "cannot write '" + path + "': the page writes no files";
    return nullptr;
  }

  void publishStats(const std::string& json) override { stats_ = json; }
  void setScriptHandler(ScriptHandler handler) override { scriptHandler_ = std::move(handler); }

  const std::string& stats() const { return stats_; }
  const std::string& runScript(const std::string& text) {
    scriptResult_ = scriptHandler_ ? scriptHandler_(text) : "the app is not running yet";
    return scriptResult_;
  }

 private:
  std::string stats_ = "{}";
  ScriptHandler scriptHandler_;
  std::string scriptResult_;
};

}  // namespace

Platform createPlatform() { return {std::make_unique<WebWindow>(), std::make_unique<WebHost>()}; }

}  // namespace sky

// The page's touch controls: stick (-1..1, y up = nose up; the knob where the finger is, the
// command its stickResponse), throttle slider 0..1 (< 0: not yet
// used, the lever stays where the keys or the start put it); active = 0 releases.
extern "C" EMSCRIPTEN_KEEPALIVE void skyscape_set_touch(float stickX, float stickY, float throttle, int active) {
  if (!sky::gWindow) return;
  sky::GamepadState t;
  t.connected = active != 0;
  if (t.connected) {
    t.leftX = std::clamp(stickX, -1.0f, 1.0f);
    t.leftY = std::clamp(stickY, -1.0f, 1.0f);
    sky::stickResponse(t.leftX, t.leftY);  // the finger's travel, dead-zoned and curved
    t.rightTrigger = std::clamp(throttle, 0.0f, 1.0f);  // classic: the slider is the thrust
    t.lever = throttle < 0.0f ? -1.0f : t.rightTrigger;  // aero: it is the lever
  }
  sky::gWindow->setTouch(t);
}

// The page's HUD button: the H key, pressed and let go.
extern "C" EMSCRIPTEN_KEEPALIVE void skyscape_cycle_hud() {
  if (!sky::gWindow) return;
  sky::gWindow->push({sky::InputEvent::Type::KeyDown, sky::Key::H});
  sky::gWindow->push({sky::InputEvent::Type::KeyUp, sky::Key::H});
}

// The page's touch brake button: the B key, held (1) or let go (0).
extern "C" EMSCRIPTEN_KEEPALIVE void skyscape_set_brakes(int held) {
  if (!sky::gWindow) return;
  sky::gWindow->push({held ? sky::InputEvent::Type::KeyDown : sky::InputEvent::Type::KeyUp, sky::Key::B});
}

// The page's speaker button: the M key, pressed and let go.
extern "C" EMSCRIPTEN_KEEPALIVE void skyscape_toggle_mute() {
  if (!sky::gWindow) return;
  sky::gWindow->push({sky::InputEvent::Type::KeyDown, sky::Key::M});
  sky::gWindow->push({sky::InputEvent::Type::KeyUp, sky::Key::M});
}

// The page's text fields: 0 while one has focus (its keys are typing, not flying), 1 after.
extern "C" EMSCRIPTEN_KEEPALIVE void skyscape_set_keyboard(int toTheApp) {
  if (sky::gWindow) sky::gWindow->setKeyboard(toTheApp != 0);
}

// Starts an input script (the desktop's --script format) from now on; returns "" or the error.
// `length` bytes: a NUL inside the text is part of it (and makes its line an error).
extern "C" EMSCRIPTEN_KEEPALIVE const char* skyscape_run_script(const char* text, int length) {
  if (!sky::gHost) return "the app is not running yet";
  return sky::gHost->runScript(text && length > 0 ? std::string(text, static_cast<std::size_t>(length)) : "").c_str();
}

extern "C" EMSCRIPTEN_KEEPALIVE void skyscape_link_flight(const std::uint8_t* bytes, int length) {
  if (bytes && length > 0) sky::gLinkedFlight.assign(bytes, bytes + length);
}

extern "C" EMSCRIPTEN_KEEPALIVE const char* skyscape_stats_json() {
  return sky::gHost ? sky::gHost->stats().c_str() : "{}";
}
