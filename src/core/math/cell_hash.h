// A grid cell's random numbers: splitmix64 over the seed and the cell, one word per draw. The
// same integers on every target (no floating point but the exact [0, 1) conversion), so what is
// hashed per cell (the forests' trees, the airfields) needs no global state.
#pragma once

#include <cstdint>

namespace sky {

class CellHash {
 public:
  CellHash(std::uint32_t seed, std::int64_t cx, std::int64_t cz)
      : state_(static_cast<std::uint64_t>(seed) * 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(cx) * 0xbf58476d1ce4e5b9ull ^
               static_cast<std::uint64_t>(cz) * 0x94d049bb133111ebull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  float unit() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }          // [0, 1), exact
  double unitDouble() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1), exact

 private:
  std::uint64_t state_;
};

}  // namespace sky
