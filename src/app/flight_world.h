// The flight's ties to the world it flies in: the world's terrain parameters from the settings,
// what the flight touches (the ground, the trees, the runways' levelled ground), where a flight
// starts (the flags' place, the nearest runway, or the default start over open ground), the view
// from the chase camera, and the airfields near enough to be painted and lit.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "app/flight_map.h"
#include "core/config/settings.h"
#include "core/flight/chase_camera.h"
#include "core/math/camera.h"
#include "core/sim/simulation.h"
#include "core/sim/world_ties.h"  // connectWorld
#include "core/terrain/terrain.h"

namespace sky {

// A new flight on the picked runway: standing on it, lined up (the aero model), or over its
// threshold flying along it (the arcade model, which has no wheels); `runway` becomes its name.
// Returns what to say of it.
std::string lineUpFlight(Simulation& sim, const MapPick& pick, FlightPreset flight, std::uint32_t seed, std::string& runway);

// The first flight of a world: where --pos says, else lined up on the airfield nearest the
// origin (--runway-start on, and one within a cell of it), else over open ground along
// --heading. `runway` is the runway lined up on ("" elsewhere); returns what to say of it.
std::string startFlight(Simulation& sim, const Terrain& terrain, const Settings& settings, std::string& runway);

// The terrain's parameters for this world's settings: its preset, erosion and airfields, and
// the trees where they are drawn (`trees`); the rest as they were.
TerrainParams worldParams(TerrainParams params, const Settings& settings, bool trees);
// Whether `params` are the world `settings` ask for (its preset, erosion and airfields).
bool sameWorld(const TerrainParams& params, const Settings& settings);

// The view from the chase camera, and its aspect for a framebuffer of `fb` (kept for an empty one).
void viewFromChase(Camera& camera, const ChaseCamera& chase, const glm::ivec2& fb);

// The airfields whose centres are within `radius` of `eye` (x, z). kRunwaysSeen: the reach of
// those whose runways may be in view (terrain.frag paints the nearest).
inline constexpr double kRunwaysSeen = 30000.0;
void airfieldsWithin(const Terrain& terrain, const glm::dvec2& eye, double radius, std::vector<Airfield>& out);

}  // namespace sky
