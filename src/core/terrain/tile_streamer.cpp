#include "core/terrain/tile_streamer.h"

#include <algorithm>
#include <cmath>

namespace sky {

TileStreamer::TileStreamer(const TerrainParams& terrain, const StreamParams& params)
    : terrain_(terrain), params_(params) {
  params_.loadRadius = std::max(params_.loadRadius, 1);
  params_.unloadRadius = std::max(params_.unloadRadius, params_.loadRadius + 1);
}

void TileStreamer::update(const glm::dvec3& focus, const glm::dvec3& viewDir) {
  centre_ = tileAt(terrain_, focus.x, focus.z, 0);
  const double size = tileSize(terrain_, 0);
  const auto distanceInTiles = [&](const TileKey& k) {
    const glm::dvec3 o = tileOrigin(terrain_, k);
    const double dx = (o.x + 0.5 * size - focus.x) / size;
    const double dz = (o.z + 0.5 * size - focus.z) / size;
    return std::sqrt(dx * dx + dz * dz);
  };

  // Free what is beyond the unload radius (in-flight tiles are simply dropped on arrival).
  const double unload = params_.unloadRadius;
  for (auto it = tiles_.begin(); it != tiles_.end();) {
    if (distanceInTiles(it->first) > unload) {
      if (it->second == State::Ready) {
        evicted_.push_back(it->first);
        --ready_;
      } else {
        --inFlight_;
      }
      it = tiles_.erase(it);
    } else {
      ++it;
    }
  }

  // Wanted: every tile whose centre is within the load radius.
  missing_.clear();
  const int r = params_.loadRadius;
  for (int dz = -r; dz <= r; ++dz) {
    for (int dx = -r; dx <= r; ++dx) {
      const TileKey k{0, centre_.x + dx, centre_.z + dz};
      if (distanceInTiles(k) <= r + 0.5 && tiles_.find(k) == tiles_.end()) missing_.push_back(k);
    }
  }

  // Best first: near, and in front of the viewer (a tile behind counts as 2 tiles further).
  glm::dvec3 dir{viewDir.x, 0.0, viewDir.z};
  const double len = std::sqrt(dir.x * dir.x + dir.z * dir.z);
  dir = len > 1e-9 ? dir / len : glm::dvec3(0.0);
  const auto score = [&](const TileKey& k) {
    const glm::dvec3 o = tileOrigin(terrain_, k);
    const double dx = (o.x + 0.5 * size - focus.x) / size;
    const double dz = (o.z + 0.5 * size - focus.z) / size;
    const double d = std::sqrt(dx * dx + dz * dz);
    const double facing = d > 1e-9 ? (dx * dir.x + dz * dir.z) / d : 1.0;
    return d + (1.0 - facing);
  };
  std::sort(missing_.begin(), missing_.end(), [&](const TileKey& a, const TileKey& b) {
    const double sa = score(a), sb = score(b);
    if (sa != sb) return sa < sb;
    return a.z != b.z ? a.z < b.z : a.x < b.x;  // deterministic order for equal scores
  });
}

std::vector<TileKey> TileStreamer::takeRequests(std::size_t max) {
  const std::size_t n = std::min(max, missing_.size());
  std::vector<TileKey> out(missing_.begin(), missing_.begin() + static_cast<std::ptrdiff_t>(n));
  missing_.erase(missing_.begin(), missing_.begin() + static_cast<std::ptrdiff_t>(n));
  for (const TileKey& k : out) tiles_.emplace(k, State::InFlight);
  inFlight_ += n;
  return out;
}

bool TileStreamer::accept(const TileKey& key) {
  const auto it = tiles_.find(key);
  if (it == tiles_.end() || it->second != State::InFlight) return false;
  it->second = State::Ready;
  --inFlight_;
  ++ready_;
  return true;
}

std::vector<TileKey> TileStreamer::takeEvictions() {
  std::vector<TileKey> out;
  out.swap(evicted_);
  return out;
}

}  // namespace sky
