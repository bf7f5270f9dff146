#include "app/map_window.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>
#include <imgui.h>

namespace sky {

namespace {

const ImU32 kShadow = IM_COL32(0, 0, 0, 200);
const ImU32 kRunway = IM_COL32(245, 245, 240, 255);
const ImU32 kPicked = IM_COL32(255, 210, 70, 255);
const ImU32 kPlane = IM_COL32(255, 225, 60, 255);
const ImU32 kTrack = IM_COL32(255, 90, 60, 230);

ImVec2 v(const glm::dvec2& p) { return ImVec2(static_cast<float>(p.x), static_cast<float>(p.y)); }

void shadowedText(ImDrawList* draw, const ImVec2& at, ImU32 colour, const char* text) {
  draw->AddText(ImVec2(at.x + 1.0f, at.y + 1.0f), kShadow, text);
  draw->AddText(at, colour, text);
}

// A scale bar's length: the longest of 1, 2, 5 x 10^k metres within a fifth of the span.
double scaleBarMetres(double span) {
  double best = 1000.0;
  for (double decade = 1000.0; decade <= span; decade *= 10.0) {
    for (const double m : {1.0, 2.0, 5.0}) {
      if (m * decade <= span / 5.0) best = m * decade;
    }
  }
  return best;
}

}  // namespace

MapActions drawMap(const MapScene& scene, float uiScale, MapShown& shown) {
  MapActions actions;
  shown.fields.clear();
  const ImGuiIO& io = ImGui::GetIO();
  // The largest square that fits with the window's title and rows, clear of the page's buttons:
  // beside them (a wide view) or below them (a tall one).
  const ImGuiStyle& style = ImGui::GetStyle();
  const float chrome = ImGui::GetFrameHeight() + 2.0f * style.WindowPadding.y + 2.0f * ImGui::GetFrameHeightWithSpacing() +
                       style.ItemSpacing.y + 4.0f * uiScale, inset = scene.topRightInset * uiScale, band = inset > 0.0f ? 56.0f * uiScale : 0.0f;
  const auto fits = [&](float w, float h) { return std::min(w * 0.94f, h - chrome); };
  const bool beside = fits(io.DisplaySize.x - inset, io.DisplaySize.y) >= fits(io.DisplaySize.x, io.DisplaySize.y - band);
  const ImVec2 area = beside ? ImVec2(io.DisplaySize.x - inset, io.DisplaySize.y) : ImVec2(io.DisplaySize.x, io.DisplaySize.y - band);
  const float side = std::floor(std::max(120.0f * uiScale, fits(area.x, area.y)));
  // Centred in its area, or right of the HUD's panel where it would cover it and there is room.
  const float half = 0.5f * side + style.WindowPadding.x, clear = scene.hudRight + 10.0f * uiScale;
  float x = area.x * 0.5f;
  if (scene.hudRight > 0.0f && x - half < clear) x = std::max(x, std::min(clear + half, area.x - half));
  ImGui::SetNextWindowPos(ImVec2(x, (beside ? 0.0f : band) + area.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  bool open = true;
  ImGui::Begin("Map (N)###map", &open,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  actions.close = !open;
  const ImVec2 corner = ImGui::GetCursorScreenPos();
  shown.picture[0] = corner.x;
  shown.picture[1] = corner.y;
  shown.picture[2] = side;
  if (scene.picture != 0) {
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(scene.picture)), ImVec2(side, side));
  } else {
    ImGui::Dummy(ImVec2(side, side));
  }
  const bool overMap = ImGui::IsItemHovered();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(corner, ImVec2(corner.x + side, corner.y + side), true);
  const double toScreen = side / kMapPixels;
  const auto screen = [&](const glm::dvec2& world) { return glm::dvec2(corner.x, corner.y) + scene.view.toPicture(world) * toScreen; };
  const double metresPerPoint = scene.view.span / side;
  if (scene.picture == 0) shadowedText(draw, ImVec2(corner.x + 12.0f * uiScale, corner.y + 12.0f * uiScale), kRunway, "Drawing the map...");

  if (scene.picture != 0 && scene.track && scene.track->size() >= 2) {
    std::vector<ImVec2> points;
    points.reserve(scene.track->size() + 1);
    for (const glm::dvec2& p : *scene.track) points.push_back(v(screen(p)));
    points.push_back(v(screen(scene.plane)));
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), kTrack, 0, 2.0f * uiScale);
  }

  const float reach = 14.0f * uiScale;  // how near the pointer picks an airfield
  const ImVec2 mouse = io.MousePos;
  // Each name beside its runway, to the right, left, above or below where it covers no name put
  // down before; where none is free it is left out (hovering still names the airfield).
  std::vector<ImVec4> labels;
  const auto labelAt = [&](const glm::dvec2& c, const char* text, ImVec2& at) {
    const ImVec2 size = ImGui::CalcTextSize(text);
    const float gap = reach * 0.8f, x = static_cast<float>(c.x), y = static_cast<float>(c.y);
    const ImVec2 tries[] = {{x + gap, y - 0.5f * size.y}, {x - gap - size.x, y - 0.5f * size.y},
                            {x - 0.5f * size.x, y - gap - size.y}, {x - 0.5f * size.x, y + gap}};
    for (const ImVec2& t : tries) {
      const ImVec4 box(t.x, t.y, t.x + size.x, t.y + size.y);
      const bool free = std::none_of(labels.begin(), labels.end(), [&](const ImVec4& o) {
        return box.x < o.z && o.x < box.z && box.y < o.w && o.y < box.w;
      });
      if (free) {
        labels.push_back(box);
        at = t;
        return true;
      }
    }
    return false;
  };
  const std::vector<std::pair<std::string, Airfield>>& fields = *scene.fields;
  for (std::size_t i = 0; scene.picture != 0 && i < fields.size(); ++i) {
    const auto& [name, field] = fields[i];
    const glm::dvec2 c = screen(field.centre);
    // The runway to scale, but never shorter than a mark can be seen.
    const double half = std::max(0.5 * field.length / metresPerPoint, 5.0 * uiScale);
    const ImVec2 a = v(c - field.along * half), b = v(c + field.along * half);
    const bool hovered = overMap && std::hypot(mouse.x - c.x, mouse.y - c.y) < reach;
    draw->AddLine(a, b, kShadow, 6.0f * uiScale);
    draw->AddLine(a, b, hovered ? kPicked : kRunway, 3.0f * uiScale);
    if (hovered) draw->AddCircle(v(c), reach, kPicked, 24, 2.0f * uiScale);
    if (ImVec2 at; labelAt(c, name.c_str(), at)) shadowedText(draw, at, hovered ? kPicked : kRunway, name.c_str());
    if (c.x >= corner.x && c.y >= corner.y && c.x < corner.x + side && c.y < corner.y + side) shown.fields.emplace_back(name, c);
    if (hovered) {
      ImGui::SetTooltip("Start lined up on %s (%.0f m, at %.0f m)", name.c_str(), field.length, field.elevation);
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) actions.lineUp = static_cast<int>(i);
    }
  }

  if (scene.picture != 0) {  // the plane, nose along its heading
    const glm::dvec2 p = screen(scene.plane), f(std::cos(scene.headingRadians), std::sin(scene.headingRadians)), r(-f.y, f.x);
    const double s = 7.0 * uiScale;
    const ImVec2 nose = v(p + f * (1.6 * s)), left = v(p - f * s + r * s), right = v(p - f * s - r * s);
    draw->AddTriangleFilled(nose, left, right, kPlane);
    draw->AddTriangle(nose, left, right, kShadow, 1.5f * uiScale);
  }

  // North, and a scale bar.
  shadowedText(draw, ImVec2(corner.x + side - 22.0f * uiScale, corner.y + 8.0f * uiScale), kRunway, "N");
  draw->AddTriangleFilled(ImVec2(corner.x + side - 18.0f * uiScale, corner.y + 26.0f * uiScale),
                          ImVec2(corner.x + side - 13.0f * uiScale, corner.y + 36.0f * uiScale),
                          ImVec2(corner.x + side - 23.0f * uiScale, corner.y + 36.0f * uiScale), kRunway);
  const double bar = scaleBarMetres(scene.view.span);
  const ImVec2 from(corner.x + 12.0f * uiScale, corner.y + side - 14.0f * uiScale);
  const ImVec2 to(from.x + static_cast<float>(bar / metresPerPoint), from.y);
  draw->AddLine(from, to, kShadow, 5.0f * uiScale);
  draw->AddLine(from, to, kRunway, 2.0f * uiScale);
  char label[32];
  std::snprintf(label, sizeof label, "%.0f km", bar / 1000.0);
  shadowedText(draw, ImVec2(from.x, from.y - 20.0f * uiScale), kRunway, label);
  draw->PopClipRect();

  if (overMap && io.MouseWheel != 0.0f) actions.zoom = io.MouseWheel > 0.0f ? 1 : -1;
  if (ImGui::Button(" - ")) actions.zoom = -1;
  ImGui::SameLine();
  if (ImGui::Button(" + ")) actions.zoom = 1;
  ImGui::SameLine();
  ImGui::Text("%.0f km%s", scene.span / 1000.0, scene.drawing ? ", drawing..." : "");
  // The hint wraps at the picture's width, so the window is as wide as the picture.
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + side);
  ImGui::TextDisabled(scene.picture == 0 ? "" : fields.empty() ? "No airfields here." : "Click an airfield to start there.");
  ImGui::PopTextWrapPos();
  ImGui::End();
  return actions;
}

}  // namespace sky
