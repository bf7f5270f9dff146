// An enum's values with their names (in flags, URL parameters, the settings file and the stats):
// one table for each enum, listing every value once, which naming, parsing and the HUD's
// choices all read.
#pragma once

#include <cstddef>
#include <string_view>

namespace sky {

template <typename E>
struct Named {
  E value;
  const char* name;
};

// The name of `value` in `table` ("?" for a value it lacks).
template <typename E, std::size_t N>
constexpr const char* nameIn(const Named<E> (&table)[N], E value) {
  for (const Named<E>& n : table) {
    if (n.value == value) return n.name;
  }
  return "?";
}

// The value `name` names in `table`; false, with `out` left as it was, for a name it lacks.
template <typename E, std::size_t N>
constexpr bool valueIn(const Named<E> (&table)[N], std::string_view name, E& out) {
  for (const Named<E>& n : table) {
    if (name == n.name) {
      out = n.value;
      return true;
    }
  }
  return false;
}

}  // namespace sky
