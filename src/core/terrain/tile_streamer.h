// Decides which terrain tiles should exist around the viewer: requests missing ones nearest
// (and in front) first, and frees those beyond the unload radius, so the number of live tiles
// stays bounded however far the flight goes. Pure bookkeeping: building and uploading happen
// elsewhere (TileBuilder, the render layer).
#pragma once

#include <cstddef>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "core/terrain/terrain.h"

namespace sky {

struct StreamParams {
  int loadRadius = 8;     // tiles (circular): requested when within this many tiles
  int unloadRadius = 10;  // tiles: freed beyond this (> loadRadius, so tiles don't flicker)
};

class TileStreamer {
 public:
  TileStreamer(const TerrainParams& terrain, const StreamParams& params);

  // Recomputes the wanted set around `focus`; `viewDir` favours tiles in front.
  void update(const glm::dvec3& focus, const glm::dvec3& viewDir);

  // Up to `max` wanted tiles not yet requested, best first; they become "in flight".
  std::vector<TileKey> takeRequests(std::size_t max);
  // A requested tile was built. False if it is no longer wanted (the caller drops it).
  bool accept(const TileKey& key);
  // Ready tiles that left the unload radius since the last call: free their GPU data.
  std::vector<TileKey> takeEvictions();

  bool isReady(const TileKey& key) const {
    const auto it = tiles_.find(key);
    return it != tiles_.end() && it->second == State::Ready;
  }
  std::size_t liveCount() const { return ready_; }
  std::size_t inFlightCount() const { return inFlight_; }
  std::size_t wantedMissingCount() const { return missing_.size(); }
  const StreamParams& params() const { return params_; }
  TileKey centre() const { return centre_; }

 private:
  enum class State { InFlight, Ready };
  TerrainParams terrain_;
  StreamParams params_;
  std::unordered_map<TileKey, State, TileKeyHash> tiles_;
  std::vector<TileKey> missing_;  // wanted, not requested; sorted best first
  std::vector<TileKey> evicted_;
  std::size_t ready_ = 0, inFlight_ = 0;
  TileKey centre_;
};

}  // namespace sky
