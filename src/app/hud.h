// The ImGui HUD: instruments, performance, settings and the help overlay. It reads the
// frame's report and edits the one settings struct; what the person asked for comes back as
// actions, which the app applies between frames.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/config/settings.h"
#include "core/flight/flight_instruments.h"
#include "core/input/input_script.h"
#include "core/report/frame_report.h"
#include "platform/platform.h"

namespace sky {

// ImGui's context and the window's side of it (the platform's backend), for as long as this
// lives: the HUD's layout is fixed, so no imgui.ini is read or written.
class HudContext {
 public:
  explicit HudContext(Window& window);
  ~HudContext();
  HudContext(const HudContext&) = delete;
  HudContext& operator=(const HudContext&) = delete;

 private:
  Window& window_;
};

struct HudState {
  bool showHelp = false;
  bool wireframeAvailable = true;
  bool touchScreen = false;  // hints for fingers, not the mouse
  float topRightInset = 0.0f;  // interface units kept clear at the top right (the page's buttons)
  bool openSettings = false;   // the next frame opens the panel's settings (the start panel's button)
  // What the last frame drew (the stats report them): its layout, and the HUD window's corner
  // and size in pixels (zero when hidden).
  HudLayout shown = HudLayout::Pilot;
  float rect[4] = {0, 0, 0, 0};
  std::vector<std::pair<std::string, glm::dvec2>> buttons;  // the panel's buttons' centres (the stats' hudButtons)
  bool shareFlights = false;  // the host makes links of flights: a Share flight button
  // What the host and the renderer offer: touch hints, the corner the page's buttons take, the wireframe.
  void fit(const HostCapabilities& host, bool wireframe) {
    touchScreen = host.touchScreen;
    topRightInset = host.topRightInset;
    shareFlights = host.shareFlights;
    wireframeAvailable = wireframe;
  }
};


// A line the HUD shows for a few seconds of the person's clock (Window::seconds, not the
// simulation's): long enough to read a path.
class HudMessage {
 public:
  void say(std::string text, double now) {
    text_ = std::move(text);
    until_ = now + kSeconds;
  }
  std::string shown(double now) const { return now < until_ ? text_ : std::string(); }
  void clearIf(std::string_view prefix) {
    if (text_.rfind(prefix, 0) == 0) text_.clear();
  }

 private:
  static constexpr double kSeconds = 6.0;
  std::string text_;
  double until_ = 0.0;
};

// What the person asked for this frame.
struct HudActions {
  bool regenerate = false;   // seed changed
  bool viewChanged = false;  // view distance changed (the slider was let go)
  bool fogChanged = false;
  bool timeChanged = false;
  bool settingsChanged = false;  // an edit finished: save the settings
  bool toggleMap = false;        // the Map button
  bool saveFlight = false;       // the Save flight button
  bool shareFlight = false;      // the Share flight button
};

HudActions drawHud(const FrameReport& report, Settings& settings, HudState& state, float uiScale);

// A script's `set` line (Simulation::takeSettings) applied to `settings` as the panel's change of
// the same option would be, and what the app must do for it; nothing is saved for it alone.
HudActions scriptedSetting(const ScriptEvent& set, Settings& settings);

// The cockpit view's horizon, pitch ladder and flight-path marker, behind the HUD's windows.
void drawCockpitInstruments(const CockpitInstruments& instruments, bool stallWarning, float uiScale);
// The cockpit's panel across the bottom quarter of the view and the canopy's frame: airspeed,
// attitude, altimeter, heading and vertical speed dials, drawn under the HUD's windows.
void drawCockpitPanel(const PanelDials& dials, const FrameReport& report, float uiScale);
// Both, for the camera in the cockpit and the plane's velocity.
void drawCockpit(const Camera& camera, const glm::dvec3& velocity, const FrameReport& report, float uiScale);

}  // namespace sky
