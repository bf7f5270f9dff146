#include "app/hud.h"

#include <algorithm>  // clamp, fill, max
#include <cmath>
#include <cstdio>
#include <iterator>   // begin, end
#include <string>

#include <imgui.h>

#include "core/flight/fixed_step.h"  // kStepsPerSecond
#include "core/input/bindings.h"

namespace sky {

HudContext::HudContext(Window& window) : window_(window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  window_.imguiInit();
}

HudContext::~HudContext() {
  window_.imguiShutdown();
  ImGui::DestroyContext();
}

namespace {

// Readable against the panel's dark background (ImGui's disabled grey is too dim for a hint).
const ImVec4 kHintColour(0.82f, 0.86f, 0.92f, 1.0f);
const ImVec4 kGoodColour(0.5f, 1.0f, 0.5f, 1.0f);  // on the ground, on the approach's line

void helpOverlay() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f), ImVec2(vp->Size.x * 0.96f, vp->Size.y * 0.92f));  // scrolls when small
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

namespace {

// Crashed, paused, stalled: shown in every layout, hidden included.
const ImVec4 kReplayColour(0.45f, 0.85f, 1.0f, 1.0f);

void warnings(const FrameReport& r, bool compact = false) {
  if (r.crashed) {
    const char* into = r.crashCause == "tree"      ? " INTO A TREE"
                       : r.crashCause == "sea"     ? " INTO THE SEA"
                       : r.crashCause == "landing" ? " LANDING"
                                                   : "";
    ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "CRASHED%s - respawning (R)", into);
  }
  if (r.replayStep >= 0) {
    const long long at = r.replayStep / kStepsPerSecond, of = r.replaySteps / kStepsPerSecond;
    ImGui::TextColored(kReplayColour, "REPLAY %lld:%02lld of %lld:%02lld", at / 60, at % 60, of / 60, of % 60);
  } else if (r.replayEnded) {
    ImGui::TextColored(kReplayColour, compact ? "REPLAY OVER - P flies on" : "REPLAY OVER - P flies on from here, recorded");
  }
  if (r.paused) ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "PAUSED (P)");
  if (r.onGround) {  // the take-off roll, step by step: the throttle, the speed, then the pull
    if (r.rotateSpeed > 0.0 && r.speed >= r.rotateSpeed) {
      ImGui::TextColored(kGoodColour, "%.0f m/s: PULL UP NOW (Down, or the stick back)", r.speed);
    } else if (r.throttle > 0.9) {
      ImGui::TextColored(kGoodColour, "TAKE-OFF ROLL - %.0f of %.0f m/s, then pull up", r.speed, r.rotateSpeed);
    } else {
      ImGui::TextColored(kGoodColour, compact ? "ON THE GROUND - full throttle to take off"
                                        : "ON THE GROUND - W: full throttle to take off; B brakes, A / D steer");
    }
  }
  if (r.stalled) {
    ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "STALL - lower the nose");
  } else if (r.stallWarning) {
    ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "Stall warning: angle of attack %.0f deg", r.angleOfAttackDeg);
  }
}

// The pilot's layout's readout: the flight's figures and the throttle's lever.
void pilotReadout(const FrameReport& r, float uiScale) {
  const float column = 150.0f * uiScale;
  ImGui::Text("Speed %5.0f m/s", r.speed);
  ImGui::SameLine(column);
  ImGui::Text("Heading %03.0f", compassHeading(r.headingDeg));
  ImGui::Text("Altitude %5.0f m", r.position.y);
  ImGui::SameLine(column);
  ImGui::Text("Climb %+5.1f m/s", r.verticalSpeed);
  ImGui::Text("Ground %7.0f m below", r.heightAboveGround());
  char lever[48];
  std::snprintf(lever, sizeof lever, "Throttle %.0f%%%s", r.throttle * 100.0, r.boost ? "  BOOST" : "");
  ImGui::ProgressBar(static_cast<float>(std::clamp(r.throttle, 0.0, 1.0)), ImVec2(2.0f * column, 0.0f), lever);
}

// Near a runway, in the air: the end to land on and how the plane stands against its approach.
// On course and on the glide path it shows green.
void approachHint(const FrameReport& r) {
  if (r.approachRunway.empty() || r.onGround || r.crashed) return;
  const double turn = r.approachTurnDeg, above = r.approachAboveGlidePath;
  constexpr double kOnCourseDeg = 3.0, kOnPathMetres = 20.0;
  char course[32], path[32];
  if (std::abs(turn) < kOnCourseDeg) {
    std::snprintf(course, sizeof course, "on course");
  } else {
    std::snprintf(course, sizeof course, "turn %s %.0f deg", turn > 0.0 ? "right" : "left", std::abs(turn));
  }
  if (std::abs(above) < kOnPathMetres) {
    std::snprintf(path, sizeof path, "on the glide path");
  } else {
    std::snprintf(path, sizeof path, "%.0f m %s", std::abs(above), above > 0.0 ? "high" : "low");
  }
  const bool good = std::abs(turn) < kOnCourseDeg && std::abs(above) < kOnPathMetres;
  ImGui::TextColored(good ? kGoodColour : kHintColour, "Land %s: %.1f km, %s, %s", r.approachRunway.c_str(),
                     r.approachDistance / 1000.0, course, path);
}

// The full layout's readout: flight, position, frame times, terrain and level of detail.
void fullReadout(const FrameReport& r, float uiScale) {
  ImGui::Text("Airspeed %6.1f m/s   Heading %03.0f", r.speed, compassHeading(r.headingDeg));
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
}

// The run's softest landing, and the softest of every run on the nearest runway.
void softestLanding(const FrameReport& r) {
  if (r.bestSinkRate >= 0.0) ImGui::Text("Softest landing %.1f m/s at %s (%d landed)", r.bestSinkRate, r.bestLanding.c_str(), r.landings);
  if (r.landingRecord >= 0.0) ImGui::Text("Your softest at %s: %.1f m/s", r.airfield.c_str(), r.landingRecord);
}

// The full layout's last lines, under the settings (so the rows above keep their places): the
// nearest airfield, and the flight's softest landing.
void fieldReadout(const FrameReport& r) {
  if (!r.airfield.empty()) {
    ImGui::Text("Airfield %s  %.1f km, bearing %03.0f  at %.0f m", r.airfield.c_str(), r.airfieldDistance / 1000.0,
                r.airfieldBearingDeg, r.airfieldElevation);
  }
  approachHint(r);
  softestLanding(r);
}

}  // namespace

HudActions drawHud(const FrameReport& r, Settings& settings, HudState& state, float uiScale) {
  HudActions actions;
  ImGuiIO& io = ImGui::GetIO();
  io.FontGlobalScale = uiScale;
  const HudLayout layout = effectiveHudLayout(settings.hudLayout, io.DisplaySize.x, io.DisplaySize.y, uiScale);
  state.shown = layout;
  const float margin = 10.0f * uiScale;
  if (layout == HudLayout::Hidden) {  // the warnings alone, without a panel
    std::fill(std::begin(state.rect), std::end(state.rect), 0.0f);
    if (r.crashed || r.paused || r.stallWarning || r.replayStep >= 0) {
      ImGui::SetNextWindowPos(ImVec2(margin, margin), ImGuiCond_Always);
      ImGui::SetNextWindowBgAlpha(0.0f);
      ImGui::Begin("Warnings", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs);
      warnings(r);
      ImGui::End();
    }
    if (state.showHelp) helpOverlay();
    return actions;
  }
  const bool compact = layout == HudLayout::Compact;
  ImGui::SetNextWindowPos(ImVec2(margin, margin), ImGuiCond_Once);
  // Never wider than the view less the page's buttons, never taller than the view: it scrolls.
  const float widest = std::max(io.DisplaySize.x - 2.0f * margin - state.topRightInset * uiScale, 160.0f * uiScale);
  // The compact panel's lines wrap (a phone's is narrow), inside the widest it may be.
  const float wrap = std::min(190.0f * uiScale, widest - 2.0f * ImGui::GetStyle().WindowPadding.x);
  ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f), ImVec2(widest,
                                                                 std::max(io.DisplaySize.y - 2.0f * margin, 60.0f * uiScale)));
  ImGui::SetNextWindowBgAlpha(compact ? 0.45f : 0.6f);
  ImGui::Begin("Skyscape", nullptr, ImGuiWindowFlags_AlwaysAutoResize | (compact ? ImGuiWindowFlags_NoTitleBar : 0));
  // The compact panel's lines wrap (a phone's is narrow).
  if (compact) ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + wrap);
  warnings(r, compact);
  if (compact) ImGui::PopTextWrapPos();
  if (layout == HudLayout::Pilot) {
    pilotReadout(r, uiScale);
    approachHint(r);
  } else if (compact) {
    ImGui::Text("%.0f m/s  %.0f m  hdg %03.0f", r.speed, r.position.y, compassHeading(r.headingDeg));
    ImGui::Text("vs %+.1f  thr %.0f%%%s  %.0f fps", r.verticalSpeed, r.throttle * 100.0, r.boost ? " BOOST" : "", r.recent.fps);
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + wrap);
    approachHint(r);
    ImGui::PopTextWrapPos();
  } else {
    fullReadout(r, uiScale);
  }
  if (!r.message.empty()) {
    if (compact) ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + wrap);
    ImGui::TextUnformatted(r.message.c_str());
    if (compact) ImGui::PopTextWrapPos();
  }
  // Hints wrap in the compact panel (a phone's is narrow).
  const auto hint = [&](const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, kHintColour);
    if (compact) {
      ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + wrap);
      ImGui::TextWrapped("%s", text);
      ImGui::PopTextWrapPos();
    } else {
      ImGui::TextUnformatted(text);
    }
    ImGui::PopStyleColor();
  };
  if (state.touchScreen) {
    hint(compact ? "Stick: steer. Slider: throttle" : "Steer with the stick (bottom left), the slider sets the throttle");
  } else if (!r.mouseCaptured) {
    hint(compact ? "Click: mouse steers. H: HUD. F1: help" : "Click the view to steer with the mouse; H for the HUD, F1 for help");
  }

  if (std::exchange(state.openSettings, false)) ImGui::SetNextItemOpen(true);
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
    bool aero = settings.flight == FlightPreset::Aero;
    if (ImGui::Checkbox("Aero flight (gravity, lift, stalls; off: arcade)", &aero)) {
      settings.flight = aero ? FlightPreset::Aero : FlightPreset::Classic;
      actions.settingsChanged = true;
    }
    if (aero) actions.settingsChanged |= ImGui::Checkbox("Flight assist (levels the wings, holds the path)", &settings.assist);
    actions.settingsChanged |= ImGui::Checkbox("Ground detail (continents; off for slow GPUs)", &settings.detail);
    bool scattering = settings.air == AirPreset::Scattering;
    if (ImGui::Checkbox("Scattering air (off: the original linear fog)", &scattering)) {
      settings.air = scattering ? AirPreset::Scattering : AirPreset::Fog;
      actions.timeChanged = true;  // the sky and the lighting are made again
      actions.settingsChanged = true;
    }
    if (scattering) ImGui::TextDisabled("air tables: %.1f ms a bake, %lld so far", r.airBakeMs, r.airBakes);
    ImGui::TextUnformatted("Shadows");
    for (const auto& [q, name] : kShadowQualities) {
      ImGui::SameLine();
      if (ImGui::RadioButton(name, settings.shadows == q)) {
        settings.shadows = q;
        actions.settingsChanged = true;
      }
    }
    ImGui::TextDisabled("shadows %s: %d cascades, %d draw calls", r.shadows.c_str(), r.shadowCascades, r.shadowDrawCalls);
    // Last in the panel: the rows above keep the places the page's tests find them at.
    actions.settingsChanged |= ImGui::Checkbox("Eroded land (continents: gullies and spurs)", &settings.erosion);
    ImGui::TextUnformatted("Trees");
    for (const auto& [q, name] : kTreeQualities) {
      ImGui::SameLine();
      // The same names as the shadows' buttons: their own ids.
      if (ImGui::RadioButton((std::string(name) + "##trees").c_str(), settings.trees == q)) {
        settings.trees = q;
        actions.settingsChanged = true;
      }
    }
    ImGui::TextDisabled("trees %s: %d near, %d far, %d draw calls", r.trees.c_str(), r.treeMeshInstances, r.treeCardInstances,
                        r.treeDrawCalls);
    const SettingRange volumeRange = settingRange(&Settings::volume);
    // The label says when M has muted it; the id stays the slider's.
    ImGui::SliderInt(r.audio == "muted" ? "Volume (muted: M)###volume" : "Volume###volume", &settings.volume,
                     static_cast<int>(volumeRange.lo), static_cast<int>(volumeRange.hi), "%d", ImGuiSliderFlags_AlwaysClamp);
    released();
    if (r.audio == "off") ImGui::TextDisabled("no sound here");
    actions.timeChanged |= sliderSetting("Moon's age", settings, &Settings::moonAge, "%.1f days");  // the night's light
    released();
    actions.settingsChanged |= ImGui::Checkbox("Airfields (continents: runways on levelled ground)", &settings.airfields);
    ImGui::TextDisabled("%s", r.renderer.c_str());
  }
  if (layout == HudLayout::Full) fieldReadout(r);
  if (layout == HudLayout::Pilot) softestLanding(r);
  // Last: the rows above keep their places.
  state.buttons.clear();
  const auto button = [&state](const char* label, const char* name) {
    const bool pressed = ImGui::SmallButton(label);
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    state.buttons.emplace_back(name, glm::dvec2(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y)));
    return pressed;
  };
  actions.toggleMap = button(state.touchScreen ? "Map" : "Map (N)", "map");
  ImGui::SameLine();
  actions.saveFlight = button("Save flight", "saveFlight");
  if (state.shareFlights) {
    ImGui::SameLine();
    actions.shareFlight = button(state.touchScreen ? "Share" : "Share flight", "shareFlight");  // a phone's panel is narrow
  }
  const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  state.rect[0] = at.x;
  state.rect[1] = at.y;
  state.rect[2] = size.x;
  state.rect[3] = size.y;
  ImGui::End();
  if (state.showHelp) helpOverlay();
  actions.settingsChanged |= actions.regenerate || actions.viewChanged;
  return actions;
}

void drawCockpitInstruments(const CockpitInstruments& in, bool stallWarning, float uiScale) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const auto at = [&](const glm::dvec2& f) { return ImVec2(static_cast<float>(f.x) * size.x, static_cast<float>(f.y) * size.y); };
  const ImU32 green = IM_COL32(120, 255, 140, 220), amber = IM_COL32(255, 200, 80, 230);
  const ImU32 colour = stallWarning ? amber : green;
  const float thick = 1.5f * uiScale;
  for (const LadderRung& r : in.ladder) {
    const ImVec2 a = at(r.from), b = at(r.to);
    if (r.degrees == 0) {
      draw->AddLine(a, b, colour, thick);
      continue;
    }
    if (r.degrees < 0) {  // below the horizon: dashed, in three pieces
      for (int i = 0; i < 3; ++i) {
        const float t0 = i / 3.0f, t1 = t0 + 0.2f;
        draw->AddLine(ImVec2(a.x + (b.x - a.x) * t0, a.y + (b.y - a.y) * t0), ImVec2(a.x + (b.x - a.x) * t1, a.y + (b.y - a.y) * t1),
                      colour, thick);
      }
    } else {
      draw->AddLine(a, b, colour, thick);
    }
    draw->AddText(ImVec2(b.x + 4.0f * uiScale, b.y - 7.0f * uiScale), colour, std::to_string(r.degrees).c_str());
  }
  if (in.flightPath) {  // a circle with wings and a fin: where the plane is going
    const ImVec2 c = at(*in.flightPath);
    const float r = 7.0f * uiScale;
    draw->AddCircle(c, r, colour, 16, thick);
    draw->AddLine(ImVec2(c.x - 3.0f * r, c.y), ImVec2(c.x - r, c.y), colour, thick);
    draw->AddLine(ImVec2(c.x + r, c.y), ImVec2(c.x + 3.0f * r, c.y), colour, thick);
    draw->AddLine(ImVec2(c.x, c.y - r), ImVec2(c.x, c.y - 2.0f * r), colour, thick);
  }
}

namespace {

constexpr float kTau = 6.2831853f;

// A point at `angle` (radians clockwise from up) and `radius` from `c`, on the screen (y down).
ImVec2 onDial(const ImVec2& c, float angle, float radius) {
  return ImVec2(c.x + radius * std::sin(angle), c.y - radius * std::cos(angle));
}

// A round dial's face, its rim and `marks` ticks over `sweep` radians from the top.
void dialFace(ImDrawList* draw, const ImVec2& c, float radius, int marks, float sweep, float uiScale) {
  draw->AddCircleFilled(c, radius, IM_COL32(18, 19, 22, 255), 40);
  draw->AddCircle(c, radius, IM_COL32(150, 152, 158, 255), 40, 1.5f * uiScale);
  for (int i = 0; i < marks; ++i) {
    const float a = sweep * static_cast<float>(i) / static_cast<float>(sweep >= kTau - 1e-3f ? marks : marks - 1);
    draw->AddLine(onDial(c, a, radius * 0.80f), onDial(c, a, radius * 0.94f), IM_COL32(225, 225, 225, 255), 1.2f * uiScale);
  }
}

void needle(ImDrawList* draw, const ImVec2& c, float angle, float length, float width, ImU32 colour) {
  draw->AddLine(onDial(c, angle + kTau / 2.0f, length * 0.15f), onDial(c, angle, length), colour, width);
}

void centredText(ImDrawList* draw, const ImVec2& at, ImU32 colour, const char* text) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  draw->AddText(ImVec2(at.x - size.x * 0.5f, at.y - size.y * 0.5f), colour, text);
}

// The attitude ball: sky over ground, their line turned with the bank and moved by the pitch,
// under a fixed aircraft symbol.
void attitudeBall(ImDrawList* draw, const ImVec2& c, float radius, const PanelDials& d, float uiScale) {
  draw->AddCircleFilled(c, radius, IM_COL32(52, 110, 190, 255), 40);
  // The horizon: along (cos r, -sin r) on the screen (its right end up in a right bank), through
  // c moved `drop` of the radius towards the ground.
  const float r = static_cast<float>(d.horizonRoll), drop = static_cast<float>(d.horizonDrop) * radius;
  const ImVec2 skyward(-std::sin(r), -std::cos(r));
  // The ground: the arc of the rim on the ground's side of the line, from one end of the line to
  // the other (half its angle round the ground's direction), which its chord closes: convex.
  constexpr int kSteps = 32;
  ImVec2 ground[kSteps + 1];
  const float towards = std::atan2(-skyward.y, -skyward.x), spread = std::acos(std::clamp(drop / radius, -1.0f, 1.0f));
  for (int i = 0; i <= kSteps; ++i) {
    const float a = towards - spread + 2.0f * spread * static_cast<float>(i) / kSteps;
    ground[i] = ImVec2(c.x + radius * std::cos(a), c.y + radius * std::sin(a));
  }
  draw->AddConvexPolyFilled(ground, kSteps + 1, IM_COL32(128, 86, 48, 255));
  const ImVec2 along(std::cos(r), -std::sin(r));
  const ImVec2 at(c.x - skyward.x * drop, c.y - skyward.y * drop);
  const float half = std::sqrt(std::max(radius * radius - drop * drop, 0.0f));
  draw->AddLine(ImVec2(at.x - along.x * half, at.y - along.y * half), ImVec2(at.x + along.x * half, at.y + along.y * half),
                IM_COL32(240, 240, 240, 255), 1.5f * uiScale);
  const ImU32 amber = IM_COL32(255, 190, 60, 255);  // the aircraft, fixed to the panel
  draw->AddLine(ImVec2(c.x - radius * 0.55f, c.y), ImVec2(c.x - radius * 0.18f, c.y), amber, 2.5f * uiScale);
  draw->AddLine(ImVec2(c.x + radius * 0.18f, c.y), ImVec2(c.x + radius * 0.55f, c.y), amber, 2.5f * uiScale);
  draw->AddCircleFilled(c, 2.5f * uiScale, amber);
  draw->AddCircle(c, radius, IM_COL32(150, 152, 158, 255), 40, 1.5f * uiScale);
}

}  // namespace

void drawCockpit(const Camera& camera, const glm::dvec3& velocity, const FrameReport& r, float uiScale) {
  drawCockpitInstruments(cockpitInstruments(camera, velocity), r.stallWarning, uiScale);
  drawCockpitPanel(panelDials(r.speed, r.position.y, r.verticalSpeed, r.headingDeg, r.pitchDeg, r.rollDeg), r, uiScale);
}

void drawCockpitPanel(const PanelDials& d, const FrameReport& r, float uiScale) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const float top = size.y * 0.76f;
  const ImU32 frame = IM_COL32(34, 36, 40, 255);
  // The canopy's frame: a post either side, leaning in, and the panel's coaming.
  const float post = std::max(6.0f * uiScale, size.x * 0.012f);
  draw->AddQuadFilled(ImVec2(0.0f, top), ImVec2(post, top), ImVec2(size.x * 0.06f + post, 0.0f), ImVec2(size.x * 0.06f, 0.0f), frame);
  draw->AddQuadFilled(ImVec2(size.x - post, top), ImVec2(size.x, top), ImVec2(size.x * 0.94f, 0.0f),
                      ImVec2(size.x * 0.94f - post, 0.0f), frame);
  draw->AddRectFilled(ImVec2(0.0f, top), size, IM_COL32(44, 46, 50, 255));
  draw->AddLine(ImVec2(0.0f, top), ImVec2(size.x, top), IM_COL32(70, 72, 78, 255), 3.0f * uiScale);
  const float radius = std::min((size.y - top) * 0.36f, size.x / 13.0f);
  const float labelY = top + (size.y - top) * 0.88f, centreY = top + (size.y - top) * 0.45f;
  const ImU32 white = IM_COL32(235, 235, 235, 255), label = IM_COL32(170, 172, 178, 255);
  const float width = 2.0f * uiScale;
  char text[32];
  const auto centreOf = [&](int i) { return ImVec2(size.x * (0.5f + 0.17f * static_cast<float>(i - 2)), centreY); };
  // A dial's name under it, where it fits between its neighbours (not on a phone held upright).
  const auto caption = [&](const ImVec2& c, const char* name) {
    if (ImGui::CalcTextSize(name).x < 0.16f * size.x) centredText(draw, ImVec2(c.x, labelY), label, name);
  };

  ImVec2 c = centreOf(0);  // airspeed
  dialFace(draw, c, radius, 11, 300.0f / 360.0f * kTau, uiScale);
  needle(draw, c, static_cast<float>(d.airspeed), radius * 0.85f, width, white);
  std::snprintf(text, sizeof text, "%.0f", r.speed);
  centredText(draw, ImVec2(c.x, c.y + radius * 0.45f), white, text);
  caption(c, "AIRSPEED m/s");

  c = centreOf(1);  // attitude
  attitudeBall(draw, c, radius, d, uiScale);
  caption(c, "ATTITUDE");

  c = centreOf(2);  // altimeter
  dialFace(draw, c, radius, 10, kTau, uiScale);
  needle(draw, c, static_cast<float>(d.altitudeThousands), radius * 0.55f, 1.8f * width, white);
  needle(draw, c, static_cast<float>(d.altitudeHundreds), radius * 0.88f, width, white);
  std::snprintf(text, sizeof text, "%.0f", r.position.y);
  centredText(draw, ImVec2(c.x, c.y + radius * 0.45f), white, text);
  caption(c, "ALTITUDE m");

  c = centreOf(3);  // heading: the card turns under a fixed mark at the top
  dialFace(draw, c, radius, 0, kTau, uiScale);
  static constexpr const char* kCardinal[4] = {"N", "E", "S", "W"};
  for (int i = 0; i < 12; ++i) {
    const float a = (static_cast<float>(i) * 30.0f - static_cast<float>(d.compassDegrees)) / 360.0f * kTau;
    if (i % 3 == 0) {
      centredText(draw, onDial(c, a, radius * 0.70f), i == 0 ? IM_COL32(255, 190, 60, 255) : white, kCardinal[i / 3]);
    } else {
      draw->AddLine(onDial(c, a, radius * 0.78f), onDial(c, a, radius * 0.94f), white, 1.2f * uiScale);
    }
  }
  draw->AddTriangleFilled(onDial(c, 0.0f, radius * 0.98f), onDial(c, -0.12f, radius * 0.80f), onDial(c, 0.12f, radius * 0.80f),
                          IM_COL32(255, 190, 60, 255));
  std::snprintf(text, sizeof text, "%03.0f", d.compassDegrees);
  centredText(draw, c, white, text);
  caption(c, "HEADING");

  c = centreOf(4);  // vertical speed: level at 9 o'clock
  dialFace(draw, c, radius, 0, kTau, uiScale);
  for (int v = -10; v <= 10; v += 5) {
    const float a = static_cast<float>(verticalSpeedAngle(v));
    draw->AddLine(onDial(c, a, radius * 0.78f), onDial(c, a, radius * 0.94f), white, 1.2f * uiScale);
  }
  needle(draw, c, static_cast<float>(d.verticalSpeed), radius * 0.85f, width, white);
  std::snprintf(text, sizeof text, "%+.1f", r.verticalSpeed);
  centredText(draw, ImVec2(c.x + radius * 0.3f, c.y + radius * 0.45f), white, text);
  caption(c, "VERT SPEED m/s");
}

HudActions scriptedSetting(const ScriptEvent& set, Settings& settings) {
  const ParsedSettings p = setSetting(set.option, set.text, settings);  // checked when the script was read
  if (!p.ok()) return {};
  const Settings& s = p.settings;
  HudActions a;
  a.regenerate = s.seed != settings.seed;
  a.viewChanged = s.viewDistance != settings.viewDistance || s.lod != settings.lod;
  a.fogChanged = s.fogStart != settings.fogStart || s.fogEnd != settings.fogEnd;
  a.timeChanged = s.timeOfDay != settings.timeOfDay || s.moonAge != settings.moonAge || s.air != settings.air;
  settings = s;  // the world, the trees and the flight model the app compares for itself
  return a;
}

}  // namespace sky
