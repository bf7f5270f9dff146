// The app's side of recorded flights (core/sim/replay.h, docs/replays.md): --replay's file read
// (main: a bad one is a usage error on the desktop, a warning in the page) and its world put in
// the settings, --record's file written when the run ends, the HUD's Save flight, and the stats'
// `stateHash` and `replay`.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config/settings.h"
#include "core/report/frame_report.h"
#include "core/sim/replay.h"
#include "core/sim/simulation.h"
#include "platform/platform.h"

namespace sky {

// Reads the recording at `path`; false with `error` naming the file and what is wrong with it.
bool readRecording(const std::string& path, Recording& out, std::string& error);
bool parseLinkedRecording(const std::vector<std::uint8_t>& bytes, Recording& out, std::string& error);  // a link's

// The settings that make a recording's world (seed, terrain, erosion, airfields, the trees where
// it has them, the flight model, the time of day): the rest, the view's, stay the person's.
void settingsForReplay(const RecordedWorld& world, Settings& settings);

// Flies `recording` in `sim` (whose world is the recording's); returns what to say of it:
// "Replaying 1:40 of flight (seed 1, continents)".
std::string startReplay(Simulation& sim, Recording recording);

// The flight recorded so far: written to --record's file (false, the host told, when it could
// not be), or saved as the HUD's Save flight asks (what to say of it).
// (or shared as a link, `share`: the host says what became of it).
bool writeRecording(const Simulation& sim, const std::string& path, Host& host);
std::string keepFlight(const Simulation& sim, Host& host, bool share);

void reportReplay(FrameReport& r, const Simulation& sim);

}  // namespace sky
