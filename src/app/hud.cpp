#include "app/hud.h"

#include <imgui.h>

namespace sky {

namespace {

void helpOverlay() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Controls", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  static const char* kRows[][2] = {
      {"W / S", "thrust / air brake"},       {"A / D", "yaw left / right"},
      {"Mouse X, Q / E, Left / Right", "roll"}, {"Mouse Y, Up / Down", "pitch (nose up / down)"},
      {"Shift", "boost (top speed x2)"},      {"R", "respawn"},
      {"C", "chase / cockpit view"},         {"P", "pause"},
      {"Click / Esc", "capture / release the mouse"}, {"F1", "this help"},
      {"F12", "screenshot"},                 {"Gamepad", "left stick pitch/roll, right stick yaw, triggers thrust, A boost"},
  };
  if (ImGui::BeginTable("keys", 2)) {
    for (const auto& row : kRows) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(row[0]);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(row[1]);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace

HudActions drawHud(const HudView& v, Settings& settings, HudState& state, float uiScale) {
  HudActions actions;
  ImGui::GetIO().FontGlobalScale = uiScale;
  ImGui::SetNextWindowPos(ImVec2(10.0f * uiScale, 10.0f * uiScale), ImGuiCond_Once);
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("Skyscape", nullptr, ImGuiWindowFlags_AlwaysAutoResize);

  if (v.crashed) ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "CRASHED - respawning (R)");
  if (v.paused) ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "PAUSED (P)");
  ImGui::Text("Airspeed %6.1f m/s   Heading %5.1f deg", v.airspeed, v.heading);
  ImGui::Text("Altitude %6.1f m ASL  %6.1f m AGL", v.altitude, v.heightAboveGround);
  ImGui::Text("Vertical %+6.1f m/s   Throttle %+4.0f%%%s", v.verticalSpeed, v.throttle * 100.0,
              v.boost ? "  BOOST" : "");
  ImGui::Text("Position %.0f, %.0f, %.0f  tile %lld, %lld", v.position.x, v.position.y, v.position.z, v.tileX, v.tileZ);
  ImGui::Separator();
  ImGui::Text("%.0f FPS  %.2f ms", v.fps, v.frameMs);
  ImGui::PlotLines("frame ms", v.frameHistoryMs.data(), static_cast<int>(v.frameHistoryMs.size()), 0,
                   nullptr, 0.0f, 50.0f, ImVec2(220.0f * uiScale, 40.0f * uiScale));
  ImGui::Text("Tiles %zu (+%zu pending)  Draws %d  Tris %lld", v.tiles, v.pendingTiles, v.drawCalls, v.triangles);
  if (!v.message.empty()) ImGui::TextUnformatted(v.message.c_str());
  if (!v.mouseCaptured) ImGui::TextDisabled("Click the view to steer with the mouse; F1 for help");

  if (ImGui::CollapsingHeader("Settings")) {
    // Sliders act while dragged where that is cheap, and are saved once let go.
    const auto released = [&] { actions.settingsChanged |= ImGui::IsItemDeactivatedAfterEdit(); };
    std::uint32_t seed = settings.seed;
    const std::uint32_t step = 1, fastStep = 100;
    if (ImGui::InputScalar("Seed", ImGuiDataType_U32, &seed, &step, &fastStep, "%u",
                           ImGuiInputTextFlags_EnterReturnsTrue)) {
      settings.seed = seed;
      actions.regenerate = true;
    }
    ImGui::SliderInt("View (tiles)", &settings.viewDistanceTiles, 2, 24);
    actions.viewChanged |= ImGui::IsItemDeactivatedAfterEdit();  // streaming restarts: on release
    released();
    float hours = static_cast<float>(settings.timeOfDay);
    if (ImGui::SliderFloat("Time of day", &hours, 0.0f, 24.0f, "%.1f h")) {
      settings.timeOfDay = hours;
      actions.timeChanged = true;
    }
    released();
    float sensitivity = static_cast<float>(settings.mouseSensitivity);
    if (ImGui::SliderFloat("Mouse sensitivity", &sensitivity, 0.5f, 10.0f, "%.1f mrad/px")) {
      settings.mouseSensitivity = sensitivity;
    }
    released();
    actions.settingsChanged |= ImGui::Checkbox("Invert pitch", &settings.invertPitch);
    float fog[2] = {static_cast<float>(settings.fogStart), static_cast<float>(settings.fogEnd)};
    if (ImGui::DragFloat2("Fog start/end (m)", fog, 10.0f, 0.0f, 20000.0f, "%.0f")) {
      settings.fogStart = fog[0];
      settings.fogEnd = fog[1];
      actions.fogChanged = true;
    }
    released();
    ImGui::TextDisabled("fog 0 / 0 follows the view distance");
    if (state.wireframeAvailable) actions.settingsChanged |= ImGui::Checkbox("Wireframe", &settings.wireframe);
    bool msaa = settings.msaa;
    if (ImGui::Checkbox("MSAA 4x (after a restart)", &msaa)) {
      settings.msaa = msaa;
      actions.settingsChanged = true;
    }
    ImGui::TextDisabled("%s", v.renderer.c_str());
  }
  ImGui::End();
  if (state.showHelp) helpOverlay();
  actions.settingsChanged |= actions.regenerate || actions.viewChanged;
  return actions;
}

}  // namespace sky
