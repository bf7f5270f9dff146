// What each key does: one table that the controls, the app and the help overlay read.
// Held actions steer while the key is down; the others act once when it goes down.
#pragma once

#include <string>
#include <vector>

#include "core/input/keys.h"

namespace sky {

enum class Action {
  None,
  // Held: steering.
  ThrottleUp, ThrottleDown, YawLeft, YawRight, PitchUp, PitchDown, RollLeft, RollRight, Brakes, Boost,
  // Once, by the simulation.
  Respawn, ToggleView,
  // Once, by the app.
  Pause, Help, ReleaseMouse, Screenshot, CycleHud, Mute, Map,
};

// The action bound to `key` (Action::None for a key with none).
Action actionFor(Key key);
bool isHeld(Action action);  // steering, as opposed to acting once

// The help overlay's rows ("Q / E, Left / Right" | "roll"), made from the bindings.
struct HelpRow {
  std::string keys;
  std::string does;
};
std::vector<HelpRow> controlsHelp();

}  // namespace sky
