// FNV-1a over bytes: the hash the golden tests keep the placements and tiles as, and the
// flight state's `stateHash` (core/sim/replay.h).
#pragma once

#include <cstddef>
#include <cstdint>

namespace sky {

inline constexpr std::uint64_t kFnvStart = 1469598103934665603ull;

inline std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace sky
