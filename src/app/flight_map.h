// The map's side of the app (N, or the HUD's Map button): open or not, its zoom, its picture
// (core/terrain/world_map.h) drawn a step a frame while open, the airfields on it, the plane's
// track, and what its window (app/map_window.h) asked for, applied between frames.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "app/map_window.h"
#include "core/report/frame_report.h"
#include "core/terrain/terrain.h"
#include "core/terrain/world_map.h"

namespace sky {

struct MapPick {  // an airfield clicked: a flight lined up on it is wanted
  std::string name;  // "Lindunis 18/36"
  Airfield field;
};

class FlightMap {
 public:
  bool open() const { return open_; }
  bool toggle() { return open_ = !open_; }  // open now
  void newWorld();   // no picture (the next world's is drawn when open), no track
  void newFlight();  // no track

  // The plane's position once a simulated second (the last hour of them).
  void record(double simTime, const glm::dvec3& position);
  // While open, once a frame before the HUD: the picture's next step (a new one when there is
  // none, the zoom changed or the plane is a quarter of the span from its middle), its airfields.
  void update(const Terrain& terrain, std::uint32_t seed, const glm::dvec2& plane);
  // The window, in ImGui's frame; `picture` is the texture of picture().
  void draw(unsigned picture, const glm::dvec2& plane, double headingRadians, float uiScale, float topRightInset, float hudRight);
  // Between frames: what the last window asked for (zoom, close); the airfield clicked, if any
  // (the map closes for it, and its track starts again).
  std::optional<MapPick> apply();

  const WorldMap& picture() const { return map_; }
  void report(FrameReport& r, bool shown) const;  // the stats' map fields (mapShown: open and drawn)

 private:
  bool open_ = false;
  int span_ = kDefaultMapSpan;  // index in kMapSpans
  WorldMap map_;
  std::vector<std::pair<std::string, Airfield>> fields_;  // on the picture shown
  int fieldsRevision_ = -1;  // the picture (WorldMap::revision) they were named for
  std::vector<glm::dvec2> track_;
  double trackTime_ = -1.0;  // the simulated second of the track's last point
  MapShown shown_;           // where the last window drew the airfields
  MapActions asked_;         // what it asked for
};

}  // namespace sky
