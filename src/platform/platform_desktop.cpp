// Desktop platform: a GLFW window with an OpenGL 3.3 core context (epoxy loads the
// functions), and a host that writes files: settings in the user's config folder, PNGs
// (screenshots through stb, 16-bit heightmaps through libpng).
#include <csignal>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <thread>
#if !defined(_WIN32)
#include <signal.h>  // sigaction
#endif

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>  // PNG screenshots (encoded in memory, written by writeFile)

#include "core/io/file_read.h"
#include "core/io/file_write.h"
#include "platform/glfw_window.h"
#include "platform/grey_png.h"  // the heightmap export's 16-bit PNGs (libpng)

namespace sky {

namespace {

class DesktopWindow final : public GlfwWindow {
 public:
  bool open(const WindowConfig& config, std::string& error) override {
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
    if (!create(config.width, config.height, config.title)) {
      error = "cannot create a window with an OpenGL 3.3 core context";
      return false;
    }
    glfwSwapInterval(1);
    glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int focused) {
      if (!focused) self(w)->push({InputEvent::Type::FocusLost});
    });
    glfwSetWindowIconifyCallback(window_, [](GLFWwindow* w, int iconified) {
      self(w)->push({iconified ? InputEvent::Type::Hidden : InputEvent::Type::Visible});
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

  void present() override { glfwSwapBuffers(window_); }

 private:
  glm::dvec2 lastCursor_{0.0};
};

// SIGINT or SIGTERM, once one has come (StopSignals).
volatile std::sig_atomic_t stopSignalSeen = 0;

void onStopSignal(int signal) { stopSignalSeen = signal; }

// Ctrl+C and SIGTERM end the run at the next frame, its outputs written; each handler is reset as
// it runs, so a second one stops the program at once, as it would have without them.
void catchStopSignals() {
#if defined(_WIN32)
  std::signal(SIGINT, onStopSignal);  // reset to the default as it runs
  std::signal(SIGTERM, onStopSignal);
#else
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
#endif
}

class DesktopHost final : public Host {
 public:
  DesktopHost() { catchStopSignals(); }
  int stopSignal() const override { return stopSignalSeen; }

  // The desktop takes scripts as --script FILE and statistics as --stats FILE.
  HostCapabilities capabilities() const override {
    HostCapabilities c;
    c.backgroundBakes = true;
    return c;
  }
  ParseMode argumentMode() const override { return ParseMode::Strict; }

  int workerThreads() const override {
    const unsigned n = std::thread::hardware_concurrency();
    return n > 2 ? static_cast<int>(n) - 1 : 1;
  }

  void warn(const std::string& message) override { std::fprintf(stderr, "skyscape: warning: %s\n", message.c_str()); }
  void fatal(const std::string& message) override { std::fprintf(stderr, "skyscape: %s\n", message.c_str()); }
  void firstFrameShown() override {}

  // None saved yet is no news; one that cannot be read (a FIFO, a device, too large) is a
  // warning, and the defaults are used, as for a malformed one.
  std::string loadSettings(const std::string& path) override { return load(settingsFile(path), "settings file", "using the defaults"); }
  bool storeSettings(const std::string& path, const std::string& text, std::string& error) override {
    return store(settingsFile(path), text, error);
  }
  std::string loadLandings(const std::string& path) override { return load(landingsFile(path), "landings file", "starting afresh"); }
  bool storeLandings(const std::string& path, const std::string& text, std::string& error) override {
    return store(landingsFile(path), text, error);
  }

  std::string load(const std::filesystem::path& file, const char* what, const char* instead) {
    constexpr std::size_t kMaxBytes = std::size_t{1} << 20;  // a few kilobytes is usual
    std::error_code ec;
    if (!std::filesystem::exists(file, ec) && !ec) return {};  // a dangling link too: the save creates its target
    std::string text, error;
    if (!readFile(file.string(), what, kMaxBytes, text, error)) warn(error + "; " + instead);
    return text;
  }
  static bool store(const std::filesystem::path& file, const std::string& text, std::string& error) {
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    return replaceFile(file.string(), text, error);
  }

  std::string saveFlight(const std::vector<std::uint8_t>& bytes, std::string& error) override {
    const std::string path = (picturesFolder() / datedName("skyscape-flight-%Y%m%d-%H%M%S.skyr")).string();
    return writeFile(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), error) ? path : std::string();
  }

  std::string saveImage(const std::string& suggestedName, int width, int height,
                        const std::vector<unsigned char>& rgba, std::string& error) override {
    std::string path = suggestedName;
    if (path.empty()) path = (picturesFolder() / datedName("skyscape-%Y%m%d-%H%M%S.png")).string();  // F12
    stbi_flip_vertically_on_write(1);  // GL rows are bottom-up
    int size = 0;
    unsigned char* png = stbi_write_png_to_mem(rgba.data(), width * 4, width, height, 4, &size);
    if (!png) {
      error = "cannot encode the PNG";
      return {};
    }
    const bool ok = writeFile(path, std::string_view(reinterpret_cast<const char*>(png), static_cast<std::size_t>(size)), error);
    STBIW_FREE(png);
    return ok ? path : std::string();
  }

  std::unique_ptr<ImageRowWriter> createGreyPng16(const std::string& path, int width, int height,
                                                  std::string& error) override {
    return createGreyPng16File(path, width, height, error);
  }

  void publishStats(const std::string&) override {}
  void setScriptHandler(ScriptHandler) override {}

 private:
  static std::string datedName(const char* format) {  // now, in local time
    char name[64];
    const std::time_t t = std::time(nullptr);
    std::strftime(name, sizeof name, format, std::localtime(&t));
    return name;
  }
  // $XDG_PICTURES_DIR, else ~/Pictures when it exists, else the current folder (as an
  // absolute path, so the HUD says where the file went).
  static std::filesystem::path picturesFolder() {
    std::error_code ec;
    if (const char* xdg = std::getenv("XDG_PICTURES_DIR"); xdg && *xdg && std::filesystem::is_directory(xdg, ec)) return xdg;
    if (const char* home = std::getenv("HOME"); home && *home) {
      const std::filesystem::path pictures = std::filesystem::path(home) / "Pictures";
      if (std::filesystem::is_directory(pictures, ec)) return pictures;
    }
    return std::filesystem::current_path(ec);
  }

  // $XDG_CONFIG_HOME/skyscape/settings.ini, else ~/.config/skyscape/settings.ini.
  static std::filesystem::path settingsFile(const std::string& path) {
    if (!path.empty()) return path;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "skyscape" / "settings.ini";
    if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".config" / "skyscape" / "settings.ini";
    return "skyscape-settings.ini";
  }
  // landings.txt beside the default settings file, NAME-landings.txt beside --settings NAME.ini.
  static std::filesystem::path landingsFile(const std::string& path) {
    const std::filesystem::path settings = settingsFile(path);
    if (path.empty() && settings.filename() == "settings.ini") return settings.parent_path() / "landings.txt";
    return settings.parent_path() / (settings.stem().string() + "-landings.txt");
  }
};

}  // namespace

Platform createPlatform() { return {std::make_unique<DesktopWindow>(), std::make_unique<DesktopHost>()}; }

}  // namespace sky
