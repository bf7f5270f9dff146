#include "app/report_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include <glm/geometric.hpp>

#include "app/replays.h"
#include "core/math/units.h"
#include "core/flight/flight_instruments.h"
#include "core/terrain/approach.h"

namespace sky {

void reportTimer(FrameReport& r, const FrameTimer& timer) {
  r.frames = timer.frames();
  r.meanFrameMs = timer.meanMs();
  r.worstFrameMs = timer.worstMs();
  r.lastFrameMs = timer.lastMs();
  r.recent = timer.recent();
  r.frameHistoryMs = timer.historyMs();
}

void reportWorld(FrameReport& r, const TerrainParams& world, TreeQuality quality) {
  r.terrain = terrainPresetName(world.preset);
  r.trees = treeQualityName(world.trees ? quality : TreeQuality::Off);
}

void reportSettings(FrameReport& r, const Settings& settings) {
  r.seed = settings.seed;
  r.timeOfDay = settings.timeOfDay;
  r.moonAge = settings.moonAge;
  r.lod = settings.lod;
  r.detail = settings.detail;
  r.air = airPresetName(settings.air);
}

void reportFlight(FrameReport& r, const Simulation& sim, const TerrainParams& params) {
  reportReplay(r, sim);
  const FlightState& s = sim.flight().state();
  r.flight = flightPresetName(sim.flight().params().model);
  if (sim.flight().params().model == FlightPreset::Aero) {
    r.angleOfAttackDeg = s.angleOfAttack * kDegreesPerRadian;
    r.rotateSpeed = sim.flight().params().rotateSpeed;
    r.stalled = s.stalled && !s.crashed;
    r.stallWarning = s.stallWarning && !s.crashed;
  }
  r.simTime = sim.time();
  r.position = s.position;
  r.speed = s.speed;
  r.headingDeg = s.headingDegrees();
  r.pitchDeg = s.pitch() * kDegreesPerRadian;
  r.rollDeg = s.roll() * kDegreesPerRadian;
  r.verticalSpeed = sim.flight().verticalSpeed();
  r.throttle = s.throttle;
  r.brakes = sim.lastInput().brakes;
  r.groundHeight = surfaceHeight(sim.ground(), s.position.x, s.position.z);
  const TileKey tile = tileAt(params, s.position.x, s.position.z);
  r.tileX = tile.x;
  r.tileZ = tile.z;
  r.boost = s.boost;
  r.crashed = s.crashed;
  r.crashCause = s.crashed ? crashCauseName(s.crashCause) : "";
  r.onGround = s.onGround;
  r.landings = s.landings;
  r.landed = s.touchdown.landed;
  r.touchdownSinkRate = s.touchdown.sinkRate;
  r.touchdownBankDeg = s.touchdown.bank * kDegreesPerRadian;
  r.touchdownSpeed = s.touchdown.speed;
  r.touchdownCentreline = s.touchdown.centreline;
  r.cockpit = sim.chase().viewMode() == ViewMode::Cockpit;
}

void reportAirfield(FrameReport& r, const std::vector<Airfield>& near, std::uint32_t seed) {
  r.runways = std::min(static_cast<int>(near.size()), TerrainRenderer::kRunways);
  const glm::dvec2 plane(r.position.x, r.position.z);
  const Airfield* nearest = nullptr;
  for (const Airfield& f : near) {
    if (!nearest || glm::length(f.centre - plane) < glm::length(nearest->centre - plane)) nearest = &f;
  }
  if (!nearest) return;
  const glm::dvec2 to = nearest->centre - plane;
  r.airfield = runwayLabel(seed, *nearest);
  r.airfieldDistance = glm::length(to);
  // Compass: north is -z, east +x.
  r.airfieldBearingDeg = std::fmod(std::atan2(to.x, -to.y) * kDegreesPerRadian + 360.0, 360.0);
  r.airfieldElevation = nearest->elevation;
  const Approach a = approachTo(*nearest, r.position, compassHeading(r.headingDeg));
  if (a.distance > kApproachHintReach || a.toThreshold <= 0.0) return;  // on the approach, not over or past the runway
  char number[8];
  std::snprintf(number, sizeof number, " %02d", a.runwayNumber);
  r.approachRunway = airfieldName(seed, *nearest) + number;
  r.approachDistance = a.distance;
  r.approachAboveGlidePath = a.aboveGlidePath;
  r.approachOffCentreline = a.offCentreline;
  r.approachTurnDeg = a.turnDegrees;
}

void reportDrawing(FrameReport& r, const DrawStats& drawn, const SceneRenderer& scene, const ShadowPass& shadows) {
  constexpr double kMiB = 1024.0 * 1024.0;
  const TreeDrawStats& trees = scene.treeStats();
  r.renderer = scene.driverName();
  r.light = scene.litByMoon() ? "moon" : "sun";
  r.shadows = shadowQualityName(shadows.quality);
  r.drawCalls = drawn.drawCalls;
  r.runwayLights = drawn.runwayLights;
  r.triangles = drawn.triangles;
  r.terrainMB = drawn.terrainBytes / kMiB;
  r.patchesPerLevel.assign(std::begin(drawn.patchesPerLevel), std::end(drawn.patchesPerLevel));
  while (!r.patchesPerLevel.empty() && r.patchesPerLevel.back() == 0) r.patchesPerLevel.pop_back();
  r.shadowCascades = static_cast<int>(shadows.setup.cascades.size());
  r.shadowDrawCalls = drawn.shadowDrawCalls;
  for (const TerrainDrawList& list : shadows.casters) r.shadowPatches.push_back(static_cast<int>(list.patches.size()));
  r.treeMeshInstances = trees.meshInstances;
  r.treeCardInstances = trees.cardInstances;
  r.treeDrawCalls = trees.drawCalls;
  r.treeShadowDrawCalls = trees.shadowDrawCalls;
  r.treeTriangles = trees.triangles;
  r.treeMB = trees.bytes / kMiB;
}

void reportTiles(FrameReport& r, const TerrainPipeline& terrain, int workers) {
  r.workers = workers;
  r.tiles = terrain.liveTiles();
  r.pendingTiles = terrain.pendingTiles();
}

void reportHud(FrameReport& r, const HudState& hud, const Settings& settings, const Window& window) {
  const glm::ivec2 fb = window.framebufferSize();
  r.width = fb.x;
  r.height = fb.y;
  r.mouseCaptured = window.mouseCaptured();
  r.touchScreen = hud.touchScreen;
  r.hudLayout = settings.hud ? hudLayoutName(hud.shown) : "hidden";
  r.hudRect.assign(std::begin(hud.rect), std::end(hud.rect));
  r.hudButtons = hud.buttons;
}

}  // namespace sky
