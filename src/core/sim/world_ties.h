// The flight's ties to the world it flies in: the ground from the height function (never from
// what is streamed, so that a flight is the same whatever was loaded), the trees' trunks and
// crowns (a crash into one is a crash), the runways the wheels may land on, and the recording
// that a new world begins (core/sim/replay.h).
#pragma once

#include <memory>

#include "core/sim/simulation.h"
#include "core/terrain/terrain.h"

namespace sky {

// `trees`: the world's trees stand (and are recorded as standing); `timeOfDay` (hours) goes into
// the recording for the viewer.
void connectWorld(Simulation& sim, const std::shared_ptr<const Terrain>& terrain, bool trees, double timeOfDay);

}  // namespace sky
