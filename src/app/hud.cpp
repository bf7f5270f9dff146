#include "app/hud.h"

#include <string>

#include <imgui.h>

#include "core/input/bindings.h"

namespace sky {

namespace {

void helpOverlay() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Controls", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  static const std::vector<HelpRow> kRows = controlsHelp();
  if (ImGui::BeginTable("keys", 2)) {
    for (const HelpRow& row : kRows) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(row.keys.c_str());
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(row.does.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

// A slider over a double setting within the range its option allows (typed values too).
bool sliderSetting(const char* label, Settings& settings, double Settings::*field, const char* format) {
  const SettingRange range = settingRange(field, settings);
  float value = static_cast<float>(settings.*field);
  const bool wide = range.lo > 0.0 && range.hi > 20.0 * range.lo;  // a logarithmic slider for ranges over decades
  if (!ImGui::SliderFloat(label, &value, static_cast<float>(range.lo), static_cast<float>(range.hi), format,
                          ImGuiSliderFlags_AlwaysClamp | (wide ? ImGuiSliderFlags_Logarithmic : 0))) {
    return false;
  }
  settings.*field = value;
  return true;
}

}  // namespace

HudActions drawHud(const FrameReport& r, Settings& settings, HudState& state, float uiScale) {
  HudActions actions;
  ImGui::GetIO().FontGlobalScale = uiScale;
  ImGui::SetNextWindowPos(ImVec2(10.0f * uiScale, 10.0f * uiScale), ImGuiCond_Once);
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("Skyscape", nullptr, ImGuiWindowFlags_AlwaysAutoResize);

  if (r.crashed) ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "CRASHED - respawning (R)");
  if (r.paused) ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "PAUSED (P)");
  ImGui::Text("Airspeed %6.1f m/s   Heading %5.1f deg", r.speed, r.headingDeg);
  ImGui::Text("Altitude %6.1f m ASL  %6.1f m AGL", r.position.y, r.heightAboveGround());
  ImGui::Text("Vertical %+6.1f m/s   Throttle %+4.0f%%%s", r.verticalSpeed, r.throttle * 100.0, r.boost ? "  BOOST" : "");
  ImGui::Text("Position %.0f, %.0f, %.0f  tile %lld, %lld", r.position.x, r.position.y, r.position.z, r.tileX, r.tileZ);
  ImGui::Separator();
  ImGui::Text("%.0f FPS  worst %.1f ms (last second)", r.recent.fps, r.recent.worstMs);
  ImGui::PlotLines("frame ms", r.frameHistoryMs.data(), static_cast<int>(r.frameHistoryMs.size()), 0, nullptr, 0.0f,
                   50.0f, ImVec2(220.0f * uiScale, 40.0f * uiScale));
  ImGui::Text("Tiles %zu (+%zu) %.0f MB  Draws %d  Tris %lld", r.tiles, r.pendingTiles, r.terrainMB, r.drawCalls,
              r.triangles);
  if (r.lod) {  // one line either way, so the panel below stays where it is
    std::string levels;  // patches per level, finest first
    for (const int n : r.patchesPerLevel) levels += (levels.empty() ? "" : " ") + std::to_string(n);
    ImGui::Text("LOD patches %d by level: %s", r.patches(), levels.c_str());
  } else {
    ImGui::TextUnformatted("LOD off: one level of tiles (at most 6 km)");
  }
  if (!r.message.empty()) ImGui::TextUnformatted(r.message.c_str());
  if (!r.mouseCaptured) ImGui::TextDisabled("Click the view to steer with the mouse; F1 for help");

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
    sliderSetting("View (m)", settings, &Settings::viewDistance, "%.0f m");
    actions.viewChanged |= ImGui::IsItemDeactivatedAfterEdit();  // streaming restarts: on release
    released();
    actions.timeChanged |= sliderSetting("Time of day", settings, &Settings::timeOfDay, "%.1f h");
    released();
    sliderSetting("Mouse sensitivity", settings, &Settings::mouseSensitivity, "%.1f mrad/px");
    released();
    actions.settingsChanged |= ImGui::Checkbox("Invert pitch", &settings.invertPitch);
    const SettingRange fogRange = settingRange(&Settings::fogEnd);
    float fog[2] = {static_cast<float>(settings.fogStart), static_cast<float>(settings.fogEnd)};
    if (ImGui::DragFloat2("Fog start/end (m)", fog, 10.0f, static_cast<float>(fogRange.lo),
                          static_cast<float>(fogRange.hi), "%.0f", ImGuiSliderFlags_AlwaysClamp)) {
      settings.fogStart = fog[0];
      settings.fogEnd = fog[1];
      actions.fogChanged = true;
    }
    released();
    ImGui::TextDisabled("fog 0 / 0 follows the view distance");
    if (state.wireframeAvailable) actions.settingsChanged |= ImGui::Checkbox("Wireframe", &settings.wireframe);
    // Below the sliders: the page's test finds them where ImGui's fixed layout puts them.
    if (ImGui::Checkbox("Quadtree LOD (views to 100 km)", &settings.lod)) {
      actions.viewChanged = true;
      actions.settingsChanged = true;
    }
    actions.settingsChanged |= ImGui::Checkbox("MSAA 4x (after a restart)", &settings.msaa);
    bool continents = settings.terrain == TerrainPreset::Continents;
    if (ImGui::Checkbox("Continents world (new; off: the original)", &continents)) {
      settings.terrain = continents ? TerrainPreset::Continents : TerrainPreset::Classic;
      actions.settingsChanged = true;  // the app starts a new world for it
    }
    actions.settingsChanged |= ImGui::Checkbox("Ground detail (continents; off for slow GPUs)", &settings.detail);
    ImGui::TextDisabled("%s", r.renderer.c_str());
  }
  ImGui::End();
  if (state.showHelp) helpOverlay();
  actions.settingsChanged |= actions.regenerate || actions.viewChanged;
  return actions;
}

}  // namespace sky
