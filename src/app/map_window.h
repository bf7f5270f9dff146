// The map window (N, or the HUD's Map button): the world around the plane from above
// (core/terrain/world_map.h's picture), the airfields with their names and runways, the plane
// and its track. Clicking an airfield asks for a flight lined up on its runway; the wheel and
// the - / + buttons zoom. Drawn with ImGui over the view, as the HUD is.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "core/terrain/airfields.h"
#include "core/terrain/world_map.h"

namespace sky {

// The spans the map zooms through, metres across.
inline constexpr double kMapSpans[] = {20000.0, 40000.0, 80000.0, 160000.0};
inline constexpr int kMapSpanCount = 4;
inline constexpr int kDefaultMapSpan = 2;  // 80 km: four airfield cells across

struct MapScene {
  unsigned picture = 0;  // the picture's texture (0: none yet)
  MapView view;          // what it shows
  bool drawing = false;  // a newer picture is on its way
  double span = 0.0;     // metres across asked for
  const std::vector<std::pair<std::string, Airfield>>* fields = nullptr;  // "Lindunis 18/36" and the airfield
  glm::dvec2 plane{0.0};
  double headingRadians = 0.0;                 // the flight model's: 0 along +x, pi/2 along +z
  const std::vector<glm::dvec2>* track = nullptr;  // where the plane has been, oldest first
  float topRightInset = 0.0f;  // interface units kept clear at the top right (the page's buttons)
  float hudRight = 0.0f;       // pixels: the HUD panel's right edge (0: none), kept clear where there is room
};

struct MapActions {
  bool close = false;
  int zoom = 0;     // +1: closer, -1: farther
  int lineUp = -1;  // the index in MapScene::fields of the airfield clicked
};

// Where the window drew the airfields whose middles are on the picture (the stats' mapFields: a
// test clicks there), in the HUD's pixels.
struct MapShown {
  std::vector<std::pair<std::string, glm::dvec2>> fields;
  double picture[3] = {0, 0, 0};  // the picture's left, top and side
};

MapActions drawMap(const MapScene& scene, float uiScale, MapShown& shown);

}  // namespace sky
