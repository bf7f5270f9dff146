// The keys Skyscape reacts to, with their names in input scripts ("W", "SHIFT", "F1") and in
// the help overlay ("Shift", "Esc"): one table for the script parser, the bindings and the
// platform layer's key mapping.
#pragma once

#include <string_view>

namespace sky {

enum class Key {
  Unknown, W, A, S, D, Q, E, R, C, P, H, M, B, N, Shift, Space, Up, Down, Left, Right, Escape, F1, F11, F12
};
inline constexpr int kKeyCount = static_cast<int>(Key::F12) + 1;

// Upper-case script name to key; Key::Unknown for any other name.
Key keyFromName(std::string_view name);
// How the help overlay writes the key ("Shift", "Up", "Esc").
std::string_view keyLabel(Key key);

}  // namespace sky
