#include "core/terrain/runway_lights.h"

#include <algorithm>
#include <cmath>

#include "core/terrain/terrain.h"

namespace sky {

using namespace runway_light;

void runwayLights(const Airfield& f, const Terrain& terrain, std::vector<RunwayLight>& out) {
  const glm::dvec2 across = f.across();
  const double halfLength = f.length / 2, halfWidth = f.width / 2;
  const auto at = [&](double u, double v, double y) {
    const glm::dvec2 p = f.centre + u * f.along + v * across;
    return glm::dvec3(p.x, y, p.y);
  };
  const glm::vec3 white(1.0f, 0.93f, 0.78f), green(0.35f, 1.0f, 0.45f);
  const double runway = f.elevation + kHeight;
  // Edge lights from end to end, the ends included.
  const int edges = static_cast<int>(std::ceil(f.length / kEdgeSpacing));
  for (int i = 0; i <= edges; ++i) {
    const double u = -halfLength + f.length * i / edges;
    for (const double side : {-1.0, 1.0}) out.push_back({at(u, side * (halfWidth + kEdgeOutside), runway), white});
  }
  // The thresholds: a row across each end.
  const int thresholdLights = static_cast<int>(std::ceil(f.width / kThresholdSpacing));
  for (const double end : {-1.0, 1.0}) {
    for (int i = 0; i <= thresholdLights; ++i) out.push_back({at(end * (halfLength + 1.0), -halfWidth + f.width * i / thresholdLights, runway), green});
  }
  // The approaches: bars of five on the extended centre line, the crossbar wider, the flash
  // running from the farthest bar to the nearest.
  const int bars = static_cast<int>(kApproachLength / kApproachSpacing);
  for (const double end : {-1.0, 1.0}) {
    for (int b = 1; b <= bars; ++b) {
      const double distanceOut = b * kApproachSpacing, u = end * (halfLength + distanceOut);
      const bool crossbar = distanceOut == kCrossbar;
      const int half = crossbar ? 7 : 2;
      const double spacing = crossbar ? 2.5 : 1.0;
      // A level bar over the highest ground under it.
      double y = runway;
      for (int k = -half; k <= half; ++k) {
        const glm::dvec3 p = at(u, k * spacing, 0.0);
        y = std::max(y, terrain.heightAt(p.x, p.z) + kHeight);
      }
      for (int k = -half; k <= half; ++k) out.push_back({at(u, k * spacing, y), white});
      out.push_back({at(u, 0.0, y + 0.3), white, static_cast<float>(bars - b) / static_cast<float>(bars)});
    }
  }
}

const std::vector<RunwayLight>& RunwayLights::of(const std::vector<Airfield>& fields, const Terrain& terrain) {
  // The same airfields: the same cells, centres and levels (a new world may keep a cell's airfield elsewhere).
  const auto same = [](const Airfield& a, const Airfield& b) {
    return a.cellX == b.cellX && a.cellZ == b.cellZ && a.centre == b.centre && a.elevation == b.elevation;
  };
  if (builds_ > 0 && std::equal(fields.begin(), fields.end(), fields_.begin(), fields_.end(), same)) return lights_;
  fields_ = fields;
  lights_.clear();
  for (const Airfield& f : fields) runwayLights(f, terrain, lights_);
  ++builds_;
  return lights_;
}

}  // namespace sky
