#include "core/terrain/tile_streamer.h"

#include <algorithm>
#include <cmath>

namespace sky {

TileStreamer::TileStreamer(const TerrainParams& terrain, const ViewRange& range)
    : terrain_(terrain), range_(range) {
  // Whatever the caller asks, a bounded circle and an unload margin of at least one tile.
  const double size = tileSize(terrain_, 0);
  const auto finite = [](double v, double otherwise) { return std::isfinite(v) ? v : otherwise; };
  const double most = maxViewMetres(range_.lod);
  range_.loadMetres = std::clamp(finite(range_.loadMetres, kMinViewMetres), kMinViewMetres, most);
  range_.unloadMetres = std::clamp(finite(range_.unloadMetres, 0.0), range_.loadMetres + size, most + 4 * size);
}

WantedTiles circleOfTiles(const TerrainParams& terrain, const ViewRange& range, const glm::dvec3& focus,
                          const glm::dvec3& viewDir) {
  const TileKey centre = tileAt(terrain, focus.x, focus.z, 0);
  const double size = tileSize(terrain, 0);
  const auto distance = [terrain, focus, size](const TileKey& k) {  // metres from the focus to the tile's centre
    const glm::dvec3 o = tileOrigin(terrain, k);
    const double dx = o.x + 0.5 * size - focus.x;
    const double dz = o.z + 0.5 * size - focus.z;
    return std::sqrt(dx * dx + dz * dz);
  };
  WantedTiles out;
  const double unload = range.unloadMetres;
  out.keep = [distance, unload](const TileKey& k) { return k.level == 0 && distance(k) <= unload; };

  // Wanted: every tile whose centre is within the load distance (and half a tile).
  const double reach = range.loadMetres + 0.5 * size;
  const int r = static_cast<int>(std::ceil(reach / size));
  for (int dz = -r; dz <= r; ++dz) {
    for (int dx = -r; dx <= r; ++dx) {
      const TileKey k{0, centre.x + dx, centre.z + dz};
      if (distance(k) <= reach) out.bestFirst.push_back(k);
    }
  }

  // Best first: near, and in front of the viewer (a tile behind counts as 2 tiles further).
  glm::dvec3 dir{viewDir.x, 0.0, viewDir.z};
  const double len = std::sqrt(dir.x * dir.x + dir.z * dir.z);
  dir = len > 1e-9 ? dir / len : glm::dvec3(0.0);
  const auto score = [&](const TileKey& k) {
    const glm::dvec3 o = tileOrigin(terrain, k);
    const double dx = (o.x + 0.5 * size - focus.x) / size;
    const double dz = (o.z + 0.5 * size - focus.z) / size;
    const double d = std::sqrt(dx * dx + dz * dz);
    const double facing = d > 1e-9 ? (dx * dir.x + dz * dir.z) / d : 1.0;
    return d + (1.0 - facing);
  };
  std::sort(out.bestFirst.begin(), out.bestFirst.end(), [&](const TileKey& a, const TileKey& b) {
    const double sa = score(a), sb = score(b);
    if (sa != sb) return sa < sb;
    return a.z != b.z ? a.z < b.z : a.x < b.x;  // deterministic order for equal scores
  });
  return out;
}

void TileStreamer::update(const glm::dvec3& focus, const glm::dvec3& viewDir) {
  update(circleOfTiles(terrain_, range_, focus, viewDir));
}

void TileStreamer::update(const WantedTiles& wanted) {
  // Free what the policy no longer keeps (in-flight tiles are simply dropped on arrival).
  for (auto it = tiles_.begin(); it != tiles_.end();) {
    if (!wanted.keep(it->first)) {
      if (it->second.state == State::Ready) {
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
  missing_.clear();
  for (const TileKey& k : wanted.bestFirst) {
    if (tiles_.find(k) == tiles_.end()) missing_.push_back(k);
  }
}

std::vector<TileKey> TileStreamer::takeRequests(std::size_t max) {
  const std::size_t n = std::min(max, missing_.size());
  std::vector<TileKey> out(missing_.begin(), missing_.begin() + static_cast<std::ptrdiff_t>(n));
  missing_.erase(missing_.begin(), missing_.begin() + static_cast<std::ptrdiff_t>(n));
  for (const TileKey& k : out) tiles_.emplace(k, Entry{});
  inFlight_ += n;
  return out;
}

bool TileStreamer::accept(const TileKey& key, float minHeight, float maxHeight) {
  const auto it = tiles_.find(key);
  if (it == tiles_.end() || it->second.state != State::InFlight) return false;
  it->second = Entry{State::Ready, minHeight, maxHeight};
  --inFlight_;
  ++ready_;
  return true;
}

void TileStreamer::forEachReady(const std::function<void(const TileKey&, float, float)>& fn) const {
  for (const auto& [key, e] : tiles_) {
    if (e.state == State::Ready) fn(key, e.minHeight, e.maxHeight);
  }
}

std::vector<TileKey> TileStreamer::takeEvictions() {
  std::vector<TileKey> out;
  out.swap(evicted_);
  return out;
}

}  // namespace sky
