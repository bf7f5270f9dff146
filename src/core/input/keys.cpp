#include "core/input/keys.h"

#include <utility>

namespace sky {

Key keyFromName(std::string_view name) {
  static constexpr std::pair<std::string_view, Key> kNames[] = {
      {"W", Key::W},         {"A", Key::A},         {"S", Key::S},        {"D", Key::D},
      {"Q", Key::Q},         {"E", Key::E},         {"R", Key::R},        {"C", Key::C},
      {"P", Key::P},         {"SHIFT", Key::Shift}, {"SPACE", Key::Space}, {"UP", Key::Up},
      {"DOWN", Key::Down},   {"LEFT", Key::Left},   {"RIGHT", Key::Right}, {"ESCAPE", Key::Escape},
      {"F1", Key::F1},       {"F11", Key::F11},     {"F12", Key::F12}};
  for (const auto& [n, k] : kNames) {
    if (name == n) return k;
  }
  return Key::Unknown;
}

}  // namespace sky
