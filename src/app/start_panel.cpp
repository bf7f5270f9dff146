#include "app/start_panel.h"

#include <string>
#include <utility>

#include <imgui.h>

namespace sky {

void StartPanel::show(const std::string& runway, FlightPreset flight, std::uint32_t seed, double rotateSpeed) {
  shown_ = true;
  rotateSpeed_ = rotateSpeed;
  aero_ = flight == FlightPreset::Aero && !runway.empty();  // the take-off's hint
  where_ = runway.empty() ? "In the air over the world of seed " + std::to_string(seed) + "."
           : aero_        ? "On the runway of " + runway + ", lined up to take off."
                          : "Over the runway of " + runway + " (the arcade model has no wheels).";
}

StartChoice StartPanel::draw(float uiScale, bool touchScreen, bool settingsShown, const float (&hudRect)[4]) {
  buttons_.clear();
  if (std::exchange(clicked_, false) && !ImGui::GetIO().WantCaptureMouse) shown_ = false;
  if (!shown_) return StartChoice::None;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImVec2 centre(vp->Size.x * 0.5f, vp->Size.y * 0.45f);
  const float margin = 10.0f * uiScale, hudRight = hudRect[0] + hudRect[2], hudBottom = hudRect[1] + hudRect[3];
  const bool covers = centre.x - 0.5f * size_[0] < hudRight && centre.y - 0.5f * size_[1] < hudBottom;
  if (size_[0] > 0.0f && hudRect[2] > 0.0f && covers) {
    if (vp->Size.x - hudRight >= size_[0] + 2.0f * margin) {
      centre.x = 0.5f * (hudRight + vp->Size.x);  // beside it
    } else {
      centre.y = hudBottom + margin + 0.5f * size_[1];  // below it
    }
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f), ImVec2(vp->Size.x * 0.94f, vp->Size.y * 0.9f));  // scrolls when small
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("Welcome to Skyscape", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 330.0f * uiScale);  // a phone's is narrow
  ImGui::TextUnformatted(where_.c_str());
  if (aero_) {
    ImGui::TextWrapped(touchScreen ? "Push the throttle slider up, and at %.0f m/s pull the stick back to lift off."
                                   : "Full throttle (W), and at %.0f m/s pull up (Down, or the mouse back) to lift off.",
                       rotateSpeed_);
  }
  ImGui::TextWrapped(touchScreen ? "The stick steers; the map shows the airfields to land on."
                                 : "Click the view to steer with the mouse. N: the map and its airfields. F1: every key.");
  ImGui::PopTextWrapPos();
  ImGui::Spacing();
  StartChoice choice = StartChoice::None;
  const auto button = [&](const char* label, const char* name, StartChoice chosen) {
    if (ImGui::Button(label)) choice = chosen;
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    buttons_[name] = {0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)};
  };
  button("Fly", "fly", StartChoice::Fly);
  ImGui::SameLine();
  button("Pick a place", "place", StartChoice::PickPlace);
  if (settingsShown) {
    ImGui::SameLine();
    button("Settings", "settings", StartChoice::Settings);
  }
  ImGui::TextColored(ImVec4(0.82f, 0.86f, 0.92f, 1.0f), touchScreen ? "A tap anywhere but these buttons flies too"
                                                                    : "Any key, or a click anywhere but these buttons, flies too");
  // A click or tap on the panel's own text flies as one on the view does.
  if (choice == StartChoice::None && ImGui::IsWindowHovered() && !ImGui::IsAnyItemHovered() && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    choice = StartChoice::Fly;
  }
  size_[0] = ImGui::GetWindowWidth();
  size_[1] = ImGui::GetWindowHeight();
  ImGui::End();
  return choice;
}

void StartPanel::report(FrameReport& r) const {
  r.startPanel = shown_;
  r.startButtons.clear();
  for (const auto& [name, at] : buttons_) r.startButtons.emplace_back(name, glm::dvec2(at[0], at[1]));
}

}  // namespace sky
