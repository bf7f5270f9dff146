#include "core/input/keys.h"

namespace sky {

namespace {

struct KeyName {
  Key key;
  std::string_view script, label;
};

constexpr KeyName kNames[] = {
    {Key::W, "W", "W"},           {Key::A, "A", "A"},          {Key::S, "S", "S"},
    {Key::D, "D", "D"},           {Key::Q, "Q", "Q"},          {Key::E, "E", "E"},
    {Key::R, "R", "R"},           {Key::C, "C", "C"},          {Key::P, "P", "P"},
    {Key::H, "H", "H"},           {Key::M, "M", "M"},          {Key::B, "B", "B"},
    {Key::N, "N", "N"},
    {Key::Shift, "SHIFT", "Shift"}, {Key::Space, "SPACE", "Space"}, {Key::Up, "UP", "Up"},
    {Key::Down, "DOWN", "Down"},  {Key::Left, "LEFT", "Left"}, {Key::Right, "RIGHT", "Right"},
    {Key::Escape, "ESCAPE", "Esc"}, {Key::F1, "F1", "F1"},     {Key::F11, "F11", "F11"},
    {Key::F12, "F12", "F12"},
};

}  // namespace

Key keyFromName(std::string_view name) {
  for (const KeyName& k : kNames) {
    if (name == k.script) return k.key;
  }
  return Key::Unknown;
}

std::string_view keyLabel(Key key) {
  for (const KeyName& k : kNames) {
    if (key == k.key) return k.label;
  }
  return "?";
}

}  // namespace sky
