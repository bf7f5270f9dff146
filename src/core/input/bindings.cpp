#include "core/input/bindings.h"

#include <algorithm>
#include <optional>

namespace sky {

namespace {

struct Binding {
  Key key;
  Action action;
};

// Every key binding, in the order the help lists keys.
constexpr Binding kBindings[] = {
    {Key::W, Action::ThrottleUp},     {Key::S, Action::ThrottleDown}, {Key::A, Action::YawLeft},
    {Key::D, Action::YawRight},       {Key::Q, Action::RollLeft},     {Key::E, Action::RollRight},
    // The arrows as a flight simulator's stick: Up pushes the nose down, Down pulls it up.
    {Key::Left, Action::RollLeft},    {Key::Right, Action::RollRight}, {Key::Down, Action::PitchUp},
    {Key::Up, Action::PitchDown},     {Key::B, Action::Brakes},       {Key::Shift, Action::Boost},
    {Key::R, Action::Respawn},
    {Key::C, Action::ToggleView},     {Key::P, Action::Pause},        {Key::Escape, Action::ReleaseMouse},
    {Key::H, Action::CycleHud},       {Key::F1, Action::Help},        {Key::F12, Action::Screenshot}, {Key::M, Action::Mute},
    {Key::N, Action::Map},
};

// One help row: the keys of `first` (paired with those of `second`, "Q / E"), between
// words for what is not a key.
struct HelpLine {
  const char* before;  // e.g. "Mouse X, "
  Action first;
  std::optional<Action> second;
  const char* does;
};

const HelpLine kHelp[] = {
    {"", Action::ThrottleUp, Action::ThrottleDown, "throttle up / down (at idle: air brake)"},
    {"", Action::YawLeft, Action::YawRight, "yaw left / right"},
    {"Mouse X, ", Action::RollLeft, Action::RollRight, "roll"},
    {"Mouse Y, ", Action::PitchUp, Action::PitchDown, "pitch (nose up / down: Up pushes it down, as a stick)"},
    {"", Action::Boost, std::nullopt, "boost (x2)"},
    {"", Action::Brakes, std::nullopt, "wheel brakes (aero, on the ground; A / D steer)"},
    {"", Action::Respawn, std::nullopt, "respawn"},
    {"", Action::ToggleView, std::nullopt, "chase / cockpit view"},
    {"", Action::Pause, std::nullopt, "pause"},
    {"Click / ", Action::ReleaseMouse, std::nullopt, "capture / release the mouse"},
    {"", Action::CycleHud, std::nullopt, "HUD: pilot, full (the developer's figures), compact, hidden"},
    {"", Action::Mute, std::nullopt, "sound off / on"},
    {"", Action::Map, std::nullopt, "map: the airfields and your track (click one to start there)"},
    {"", Action::Help, std::nullopt, "this help"},
    {"", Action::Screenshot, std::nullopt, "screenshot"},
};

std::vector<Key> keysFor(Action action) {
  std::vector<Key> keys;
  for (const Binding& b : kBindings) {
    if (b.action == action) keys.push_back(b.key);
  }
  return keys;
}

}  // namespace

Action actionFor(Key key) {
  for (const Binding& b : kBindings) {
    if (b.key == key) return b.action;
  }
  return Action::None;
}

bool isHeld(Action action) { return action >= Action::ThrottleUp && action <= Action::Boost; }

std::vector<HelpRow> controlsHelp() {
  std::vector<HelpRow> rows;
  for (const HelpLine& line : kHelp) {
    const std::vector<Key> first = keysFor(line.first);
    const std::vector<Key> second = line.second ? keysFor(*line.second) : std::vector<Key>{};
    std::string keys = line.before;
    for (std::size_t i = 0; i < std::max(first.size(), second.size()); ++i) {
      if (i > 0) keys += ", ";
      if (i < first.size()) keys += keyLabel(first[i]);
      if (i < first.size() && i < second.size()) keys += " / ";
      if (i < second.size()) keys += keyLabel(second[i]);
    }
    rows.push_back({keys, line.does});
  }
  rows.push_back({"Gamepad", "left stick pitch/roll, right stick yaw, triggers thrust, A boost"});
  return rows;
}

}  // namespace sky
