// Desktop platform: GLFW window with an OpenGL 3.3 core context (epoxy loads the functions).
#define GLFW_INCLUDE_NONE  // GL itself is the render layer's
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <imgui_impl_glfw.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>  // PNG screenshots

#include "platform/glfw_keys.h"
#include "platform/platform.h"

namespace sky {

namespace {

class DesktopPlatform final : public Platform {
 public:
  ~DesktopPlatform() override {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
  }

  bool init(const PlatformConfig& config, std::string& error) override {
    glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "GLFW error %d: %s\n", code, text); });
    if (!glfwInit()) {
      error = "cannot initialise GLFW (is there a display? try DISPLAY=:0 or xvfb-run)";
      return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, config.msaa ? 4 : 0);
    window_ = glfwCreateWindow(config.width, config.height, config.title.c_str(), nullptr, nullptr);
    if (!window_) {
      error = "cannot create a window with an OpenGL 3.3 core context";
      return false;
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
      if (action == GLFW_REPEAT) return;
      self(w)->events_.push_back({action == GLFW_PRESS ? InputEvent::Type::KeyDown : InputEvent::Type::KeyUp,
                                  keyFromGlfw(key)});
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
      if (action == GLFW_PRESS) self(w)->events_.push_back({InputEvent::Type::MouseButtonDown, Key::Unknown, button});
    });
    glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int focused) {
      if (!focused) self(w)->events_.push_back({InputEvent::Type::FocusLost});
    });
    glfwSetWindowIconifyCallback(window_, [](GLFWwindow* w, int iconified) {
      self(w)->events_.push_back({iconified ? InputEvent::Type::Hidden : InputEvent::Type::Visible});
    });
    glfwGetCursorPos(window_, &lastCursor_.x, &lastCursor_.y);
    return true;
  }

  void run(const std::function<bool()>& frame) override {
    while (!glfwWindowShouldClose(window_) && frame()) {
    }
  }

  double seconds() const override { return glfwGetTime(); }

  glm::ivec2 framebufferSize() const override {
    glm::ivec2 size;
    glfwGetFramebufferSize(window_, &size.x, &size.y);
    return size;
  }

  float uiScale() const override {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(window_, &x, &y);
    return x;
  }

  std::vector<InputEvent> pollEvents() override {
    glfwPollEvents();
    std::vector<InputEvent> out;
    out.swap(events_);
    return out;
  }

  glm::dvec2 mouseDelta() override {
    glm::dvec2 p;
    glfwGetCursorPos(window_, &p.x, &p.y);
    const glm::dvec2 d = p - lastCursor_;
    lastCursor_ = p;
    return d;
  }

  bool mouseCaptured() const override { return glfwGetInputMode(window_, GLFW_CURSOR) == GLFW_CURSOR_DISABLED; }
  void setMouseCaptured(bool captured) override {
    glfwSetInputMode(window_, GLFW_CURSOR, captured ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
    glfwGetCursorPos(window_, &lastCursor_.x, &lastCursor_.y);
  }

  GamepadState gamepad() const override { return readJoystick(GLFW_JOYSTICK_1); }
  void present() override { glfwSwapBuffers(window_); }

  void imguiInit() override { ImGui_ImplGlfw_InitForOpenGL(window_, true); }
  void imguiNewFrame() override { ImGui_ImplGlfw_NewFrame(); }
  void imguiShutdown() override { ImGui_ImplGlfw_Shutdown(); }

  int workerThreads() const override {
    const unsigned n = std::thread::hardware_concurrency();
    return n > 2 ? static_cast<int>(n) - 1 : 1;
  }


  void warn(const std::string& message) override { std::fprintf(stderr, "skyscape: warning: %s\n", message.c_str()); }
  void fatal(const std::string& message) override { std::fprintf(stderr, "skyscape: %s\n", message.c_str()); }
  void firstFrameShown() override {}
  void publishStats(const std::string&) override {}
  void setScriptHandler(ScriptHandler) override {}  // the desktop takes --script FILE

  std::string loadSettings(const std::string& path) override {
    std::ifstream in(settingsFile(path));
    if (!in) return {};
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  void storeSettings(const std::string& path, const std::string& text) override {
    const std::filesystem::path file = settingsFile(path);
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    // Written beside, then renamed over: a crash mid-write never leaves half a file.
    const std::filesystem::path partial = file.string() + ".partial";
    {
      std::ofstream out(partial);
      out << text;
      if (!out) {
        warn("cannot save settings to '" + file.string() + "'");
        return;
      }
    }
    std::filesystem::rename(partial, file, ec);
    if (ec) warn("cannot save settings to '" + file.string() + "': " + ec.message());
  }

  std::string saveImage(const std::string& suggestedName, int width, int height,
                        const std::vector<unsigned char>& rgba) override {
    std::string path = suggestedName;
    if (path.empty()) {
      char name[64];
      const std::time_t t = std::time(nullptr);
      std::strftime(name, sizeof name, "skyscape-%Y%m%d-%H%M%S.png", std::localtime(&t));
      path = name;
    }
    stbi_flip_vertically_on_write(1);  // GL rows are bottom-up
    if (!stbi_write_png(path.c_str(), width, height, 4, rgba.data(), width * 4)) return {};
    return path;
  }

 private:
  // $XDG_CONFIG_HOME/skyscape/settings.ini, else ~/.config/skyscape/settings.ini.
  static std::filesystem::path settingsFile(const std::string& path) {
    if (!path.empty()) return path;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "skyscape" / "settings.ini";
    if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".config" / "skyscape" / "settings.ini";
    if (const char* appData = std::getenv("APPDATA"); appData && *appData) return std::filesystem::path(appData) / "skyscape" / "settings.ini";
    return "skyscape-settings.ini";
  }

  static DesktopPlatform* self(GLFWwindow* w) { return static_cast<DesktopPlatform*>(glfwGetWindowUserPointer(w)); }

  GLFWwindow* window_ = nullptr;
  std::vector<InputEvent> events_;
  glm::dvec2 lastCursor_{0.0};
};

}  // namespace

ParseMode Platform::argumentMode() { return ParseMode::Strict; }

std::unique_ptr<Platform> Platform::create() { return std::make_unique<DesktopPlatform>(); }

}  // namespace sky
