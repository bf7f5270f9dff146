#include "app/world_terrain.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace sky {

WorldTerrain::WorldTerrain(std::uint32_t seed, const StreamParams& stream, int workers,
                           TerrainRenderer& renderer)
    : terrain_(std::make_shared<Terrain>(seed)),
      streamer_(terrain_->params(), stream),
      builder_(terrain_, workers),
      renderer_(renderer) {
  renderer_.clear();
}

void WorldTerrain::update(const glm::dvec3& focus, const glm::dvec3& viewDir, const TerrainBudget& budget) {
  const auto start = std::chrono::steady_clock::now();
  focus_ = focus;
  streamer_.update(focus, viewDir);
  for (const TileKey& key : streamer_.takeEvictions()) {
    renderer_.remove(key);
    uploads_.erase(std::remove_if(uploads_.begin(), uploads_.end(), [&](const auto& m) { return m->key == key; }),
                   uploads_.end());
  }

  // Keep the build queue short so priorities follow the flight.
  const std::size_t target = static_cast<std::size_t>(std::max(builder_.workers(), 1)) * 2 + 2;
  const std::size_t queued = builder_.queued();
  if (queued < target) {
    for (const TileKey& key : streamer_.takeRequests(target - queued)) builder_.submit(key);
  }
  if (builder_.workers() == 0) builder_.buildOnCaller(budget.buildSecondsPerFrame);

  for (auto& mesh : builder_.collect()) {
    if (streamer_.accept(mesh->key)) uploads_.push_back(std::move(mesh));
  }
  // Upload nearest first, a few per frame.
  const auto distance2 = [&](const std::unique_ptr<TileMesh>& m) {
    const double dx = m->origin.x - focus_.x, dz = m->origin.z - focus_.z;
    return dx * dx + dz * dz;
  };
  std::sort(uploads_.begin(), uploads_.end(),
            [&](const auto& a, const auto& b) { return distance2(a) < distance2(b); });
  const int n = std::min<int>(budget.uploadsPerFrame, static_cast<int>(uploads_.size()));
  for (int i = 0; i < n; ++i) renderer_.upload(*uploads_[i]);
  uploads_.erase(uploads_.begin(), uploads_.begin() + n);
  lastUpdateMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

int WorldTerrain::missingAhead(const glm::dvec3& focus, const glm::dvec3& dir, double metres) const {
  const double len = std::sqrt(dir.x * dir.x + dir.z * dir.z);
  if (len < 1e-9) return 0;
  const double step = tileSize(terrain_->params(), 0) * 0.5;
  int missing = 0;
  for (double d = 0.0; d <= metres; d += step) {
    const double x = focus.x + dir.x / len * d, z = focus.z + dir.z / len * d;
    missing += !renderer_.hasTile(tileAt(terrain_->params(), x, z));
  }
  return missing;
}

}  // namespace sky
