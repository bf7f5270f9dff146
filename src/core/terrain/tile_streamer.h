// Keeps the terrain tiles a policy wants: requests missing ones best first, and frees those
// the policy no longer keeps, so the number of live tiles stays bounded however far the flight
// goes. Two policies: a circle of finest-level tiles around the viewer, nearest (and in front)
// first, freed beyond the unload distance; or the quadtree selection's nodes (lod_selection.h).
// Pure bookkeeping, and the one record of what is live: a tile is "ready" from the moment it
// is handed to the render layer until it is evicted. Building and uploading happen elsewhere
// (TileBuilder, TerrainPipeline).
#pragma once

#include <cstddef>
#include <functional>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "core/terrain/terrain.h"
#include "core/terrain/view_range.h"

namespace sky {

// What a policy wants this frame.
struct WantedTiles {
  std::vector<TileKey> bestFirst;               // to request, best first (held ones are skipped)
  std::function<bool(const TileKey&)> keep;     // held tiles for which this is false are freed
};

// The circle policy: level-0 tiles whose centre is within the load distance (and half a
// tile), nearest and in front first; kept up to the unload distance.
WantedTiles circleOfTiles(const TerrainParams& terrain, const ViewRange& range, const glm::dvec3& focus,
                          const glm::dvec3& viewDir);

class TileStreamer {
 public:
  TileStreamer(const TerrainParams& terrain, const ViewRange& range);

  // Recomputes the wanted set around `focus` with the circle policy; `viewDir` favours tiles in front.
  void update(const glm::dvec3& focus, const glm::dvec3& viewDir);
  // Takes the wanted set from a policy.
  void update(const WantedTiles& wanted);

  // Up to `max` wanted tiles not yet requested, best first; they become "in flight".
  std::vector<TileKey> takeRequests(std::size_t max);
  // A requested tile is handed to the render layer, with its height range (for culling).
  // False if it is no longer wanted (the caller drops it).
  bool accept(const TileKey& key, float minHeight, float maxHeight);
  // Ready tiles that left the unload distance since the last call: free their GPU data.
  std::vector<TileKey> takeEvictions();

  bool isInFlight(const TileKey& key) const {
    const auto it = tiles_.find(key);
    return it != tiles_.end() && it->second.state == State::InFlight;
  }
  bool isReady(const TileKey& key) const {
    const auto it = tiles_.find(key);
    return it != tiles_.end() && it->second.state == State::Ready;
  }
  // A ready tile's height range; false if it is not ready.
  bool readyHeights(const TileKey& key, float& minHeight, float& maxHeight) const {
    const auto it = tiles_.find(key);
    if (it == tiles_.end() || it->second.state != State::Ready) return false;
    minHeight = it->second.minHeight;
    maxHeight = it->second.maxHeight;
    return true;
  }
  // Each ready tile with its height range, in no particular order.
  void forEachReady(const std::function<void(const TileKey&, float minHeight, float maxHeight)>& fn) const;
  std::size_t liveCount() const { return ready_; }
  std::size_t inFlightCount() const { return inFlight_; }
  std::size_t wantedMissingCount() const { return missing_.size(); }
  const ViewRange& range() const { return range_; }  // as served: bounded, finite

 private:
  enum class State { InFlight, Ready };
  struct Entry {
    State state = State::InFlight;
    float minHeight = 0.0f, maxHeight = 0.0f;
  };
  TerrainParams terrain_;
  ViewRange range_;
  std::unordered_map<TileKey, Entry, TileKeyHash> tiles_;
  std::vector<TileKey> missing_;  // wanted, not requested; sorted best first
  std::vector<TileKey> evicted_;
  std::size_t ready_ = 0, inFlight_ = 0;
};

}  // namespace sky
