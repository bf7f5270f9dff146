// The run's start, step by step, on a person's clock (Window::seconds: in the page the time since
// the navigation began, on the desktop since the window system started): the time each step of
// the start ended, in order, for the stats (`startupMs`) and the page's bench. The steps after
// the first frame (the first world whole, at some level) are told once each; a new world later
// in the run is no start and adds nothing.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace sky {

// The start's steps after the window, as a loading screen names them while each runs (in the
// page the app runs one a frame, so that each is seen): the world and the start point, the
// scene's shaders and buffers, the air's first tables, the first frame's terrain and drawing.
inline constexpr const char* kStartingSteps[] = {
    "Making the world and finding where the flight starts…", "Compiling the shaders…", "Baking the air's first tables…",
    "Building the terrain in view and drawing the first frame…"};
inline constexpr int kStartingStepCount = static_cast<int>(sizeof kStartingSteps / sizeof kStartingSteps[0]);

class StartupLog {
 public:
  // The step `name` ended at `seconds`; nothing once the first frame was shown.
  void step(const char* name, double seconds);
  void firstFrame(double seconds);  // step "first-frame": the start's own steps are over
  void viewWhole(double seconds);   // step "view-whole", once, after the first frame
  bool whole() const { return whole_; }
  // After each frame is shown: the first frame (true the first time: tell the host), and the
  // view whole once it is (`whole`).
  bool frameShown(double seconds, bool whole);
  // Names and milliseconds, in order.
  const std::vector<std::pair<std::string, double>>& steps() const { return steps_; }

 private:
  std::vector<std::pair<std::string, double>> steps_;
  bool firstFrame_ = false, whole_ = false;
};

}  // namespace sky
