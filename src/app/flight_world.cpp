#include "app/flight_world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <glm/geometric.hpp>

#include "core/math/units.h"

namespace sky {

std::string lineUpFlight(Simulation& sim, const MapPick& pick, FlightPreset flight, std::uint32_t seed, std::string& runway) {
  runway = pick.name;
  const RunwayStart start = lineUp(pick.field);
  char number[8];
  std::snprintf(number, sizeof number, "%02d", pick.field.lowNumber());  // the end it leaves from
  const std::string end = airfieldName(seed, pick.field) + " runway " + number;
  if (flight != FlightPreset::Aero) {
    constexpr double kArcadeHeight = 60.0;
    sim.start(start.wheels + glm::dvec3(0.0, kArcadeHeight, 0.0), start.headingRadians, false);
    return "Over " + end + " (the arcade model has no wheels)";
  }
  sim.park(start.wheels, start.headingRadians);
  char rotate[48];
  std::snprintf(rotate, sizeof rotate, ": full throttle (W), pull up (Down) at %.0f m/s", sim.flight().params().rotateSpeed);
  return "Lined up on " + end + rotate;
}

std::string startFlight(Simulation& sim, const Terrain& terrain, const Settings& settings, std::string& runway) {
  runway.clear();
  if (!settings.startPosition && settings.runwayStart) {
    std::vector<Airfield> fields;  // within a cell or so of the origin
    const double reach = airfield::kCell;
    terrain.airfieldsNear(-reach, -reach, reach, reach, fields);
    const auto nearest = std::min_element(fields.begin(), fields.end(), [](const Airfield& a, const Airfield& b) {
      return glm::length(a.centre) < glm::length(b.centre);
    });
    if (nearest != fields.end()) {
      return lineUpFlight(sim, {runwayLabel(settings.seed, *nearest), *nearest}, settings.flight, settings.seed, runway);
    }
  }
  const double heading = settings.headingDegrees / kDegreesPerRadian;
  sim.start(settings.startPosition ? *settings.startPosition : defaultStart(terrain, heading), heading, !settings.startPosition);
  return {};
}

TerrainParams worldParams(TerrainParams params, const Settings& settings, bool trees) {
  params.preset = settings.terrain;
  params.erosion = settings.erosion;
  params.airfields = settings.airfields;
  params.trees = trees;
  return params;
}

bool sameWorld(const TerrainParams& params, const Settings& settings) {
  return params.preset == settings.terrain && params.erosion == settings.erosion && params.airfields == settings.airfields;
}

void viewFromChase(Camera& camera, const ChaseCamera& chase, const glm::ivec2& fb) {
  camera.position = chase.position();
  camera.lookAlong(chase.front(), chase.up());
  if (fb.x > 0 && fb.y > 0) camera.aspect = static_cast<float>(fb.x) / static_cast<float>(fb.y);
}

void airfieldsWithin(const Terrain& terrain, const glm::dvec2& eye, double radius, std::vector<Airfield>& out) {
  terrain.airfieldsNear(eye.x - radius, eye.y - radius, eye.x + radius, eye.y + radius, out);
  out.erase(std::remove_if(out.begin(), out.end(), [&](const Airfield& f) { return glm::length(f.centre - eye) > radius; }),
            out.end());
}

}  // namespace sky
