#include "app/flight_map.h"

#include <algorithm>
#include <iterator>

#include <glm/geometric.hpp>

namespace sky {

void FlightMap::newWorld() {
  map_.clear();
  fields_.clear();
  fieldsRevision_ = -1;
  newFlight();
}

void FlightMap::newFlight() {
  track_.clear();
  trackTime_ = -1.0;
}

void FlightMap::record(double simTime, const glm::dvec3& position) {
  constexpr double kEvery = 1.0;         // simulated seconds between points
  constexpr std::size_t kPoints = 3600;  // an hour of them
  if (trackTime_ >= 0.0 && simTime < trackTime_ + kEvery) return;
  trackTime_ = simTime;
  track_.emplace_back(position.x, position.z);
  if (track_.size() > kPoints) track_.erase(track_.begin());  // once a second: cheaper than a deque's code in the page
}

void FlightMap::update(const Terrain& terrain, std::uint32_t seed, const glm::dvec2& plane) {
  const double span = kMapSpans[span_];
  const MapView& basis = map_.drawing() ? map_.drawingView() : map_.shown();
  if ((!map_.hasPicture() && !map_.drawing()) || basis.span != span || glm::length(plane - basis.centre) > 0.25 * span) {
    map_.begin(MapView{plane, span});
  }
  map_.step(terrain);
  if (!map_.hasPicture()) {
    fields_.clear();
    fieldsRevision_ = -1;
    return;
  }
  if (map_.revision() == fieldsRevision_) return;  // named once a picture
  fieldsRevision_ = map_.revision();
  fields_.clear();
  const MapView& v = map_.shown();
  std::vector<Airfield> fields;
  terrain.airfieldsNear(v.centre.x - v.span / 2, v.centre.y - v.span / 2, v.centre.x + v.span / 2, v.centre.y + v.span / 2, fields);
  for (const Airfield& f : fields) fields_.emplace_back(runwayLabel(seed, f), f);
}

void FlightMap::draw(unsigned picture, const glm::dvec2& plane, double headingRadians, float uiScale, float topRightInset,
                     float hudRight) {
  shown_ = MapShown{};
  if (!open_) return;
  const MapScene scene{picture, map_.shown(), map_.drawing(), kMapSpans[span_], &fields_, plane, headingRadians, &track_, topRightInset, hudRight};
  asked_ = drawMap(scene, uiScale, shown_);
}

std::optional<MapPick> FlightMap::apply() {
  const MapActions asked = std::exchange(asked_, MapActions{});
  span_ = std::clamp(span_ - asked.zoom, 0, kMapSpanCount - 1);
  if (asked.close) open_ = false;
  if (asked.lineUp < 0 || asked.lineUp >= static_cast<int>(fields_.size())) return std::nullopt;
  open_ = false;
  MapPick pick{fields_[static_cast<std::size_t>(asked.lineUp)].first, fields_[static_cast<std::size_t>(asked.lineUp)].second};
  newFlight();  // a flight from the runway picked: its track starts there
  return pick;
}

void FlightMap::report(FrameReport& r, bool shown) const {
  r.mapShown = open_ && shown;
  r.mapReady = map_.hasPicture() && !map_.drawing();
  r.mapSpan = kMapSpans[span_];
  r.mapTrack = static_cast<int>(track_.size());
  r.mapFields = shown_.fields;
  r.mapPicture.assign(std::begin(shown_.picture), std::end(shown_.picture));
}

}  // namespace sky
