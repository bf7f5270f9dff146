// The start panel: what a run opens with when no place was asked for (no --pos, no link's pos):
// where the plane is, how to take off, and three ways on: fly, pick a place on the map, or the
// settings. Any key, or a click or tap on the view outside it, is "fly" (the key goes on to do
// what it does: W dismisses the panel and opens the throttle).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "core/config/settings.h"
#include "core/report/frame_report.h"

namespace sky {

enum class StartChoice { None, Fly, PickPlace, Settings };

class StartPanel {
 public:
  // `runway`: the one the flight starts lined up on ("Lindunis 18/36"; "" in the air); `aero`:
  // the model with wheels (on a runway, the take-off's hint: pull up at `rotateSpeed` m/s), not
  // the arcade one.
  void show(const std::string& runway, FlightPreset flight, std::uint32_t seed, double rotateSpeed);
  void dismiss() { shown_ = false; }
  // A click or tap the HUD did not want as the last frame ended: the next draw() dismisses the
  // panel unless it lands on ImGui's windows now (the pointer may have moved there since).
  void clickedView() { clicked_ = shown_; }
  bool shown() const { return shown_; }
  // In ImGui's frame while shown: the panel in the middle of the view, or beside or below the
  // HUD's panel (`hudRect`: x, y, width, height in pixels) where it would cover it; what was clicked.
  StartChoice draw(float uiScale, bool touchScreen, bool settingsShown, const float (&hudRect)[4]);
  // Shown or not, and where the last frame drew its buttons (the stats' startPanel, startButtons).
  void report(FrameReport& r) const;

 private:
  bool shown_ = false, aero_ = true, clicked_ = false;
  std::string where_;
  double rotateSpeed_ = 0.0;
  float size_[2] = {0.0f, 0.0f};  // the last frame's, pixels (none before the first)
  std::map<std::string, std::array<float, 2>> buttons_;  // "fly", "place", "settings": their middles, HUD pixels
};

}  // namespace sky
