// The frame report's parts, each from what owns it: the frame timer, the flight, and what the
// renderer drew. The app's report() puts them together with the settings and the HUD's.
#pragma once

#include <vector>

#include "app/hud.h"
#include "app/shadow_pass.h"
#include "core/config/settings.h"
#include "core/report/frame_report.h"
#include "core/report/stats.h"
#include "core/sim/simulation.h"
#include "core/sky/shadow_cascades.h"
#include "core/terrain/terrain.h"
#include "core/terrain/terrain_pipeline.h"
#include "render/scene_renderer.h"

namespace sky {

void reportTimer(FrameReport& r, const FrameTimer& timer);
// What the settings say (the seed, the time of day, the level of detail, the ground's detail, the air).
void reportSettings(FrameReport& r, const Settings& settings);
// The world's terrain preset, and its trees (`quality` where the world has them, else off).
void reportWorld(FrameReport& r, const TerrainParams& world, TreeQuality quality);
// The plane, its model and view, and the ground under it (its tile counted in `params`' tiles).
void reportFlight(FrameReport& r, const Simulation& sim, const TerrainParams& params);
// The nearest of the airfields `near` the plane (after reportFlight), and the runways painted.
void reportAirfield(FrameReport& r, const std::vector<Airfield>& near, std::uint32_t seed);
// The view's and the shadow pass's draw calls, triangles and memory, terrain and trees, the
// renderer, the light and the shadows' quality.
void reportDrawing(FrameReport& r, const DrawStats& drawn, const SceneRenderer& scene, const ShadowPass& shadows);

// The terrain's tiles live and waiting, and the workers building them.
void reportTiles(FrameReport& r, const TerrainPipeline& terrain, int workers);
// The window's size and pointer, and what the HUD showed where (its layout, its rectangle).
void reportHud(FrameReport& r, const HudState& hud, const Settings& settings, const Window& window);

}  // namespace sky
