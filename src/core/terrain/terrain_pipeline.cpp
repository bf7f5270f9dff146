#include "core/terrain/terrain_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_set>
#include <utility>

#include "core/math/frustum.h"

namespace sky {

TerrainPipeline::TerrainPipeline(std::uint32_t seed, const ViewRange& range, int workers, const TerrainParams& params)
    : terrain_(std::make_shared<Terrain>(seed, params)),
      range_(range),
      streamer_(terrain_->params(), range),
      forests_(terrain_->params(), range),
      builder_(terrain_, workers) {}

WantedTiles TerrainPipeline::wantedForests(const glm::dvec3& eye, double h) const {
  WantedTiles w;
  if (!range_.lod || !terrain_->params().trees || !(forestReach_ > 0.0)) {
    w.keep = [](const TileKey&) { return false; };
    return w;
  }
  const TerrainParams& p = terrain_->params();
  // Nearer than half the finest level's range every finest tile is drawn as a finest patch,
  // which has its own trees; a tile's margin either way keeps what flickers across an edge.
  const double inner = 0.5 * lodRange(lod_, 0), reach = forestReach_, size = tileSize(p, 0);
  const TileKey lo = tileAt(p, eye.x - reach, eye.z - reach), hi = tileAt(p, eye.x + reach, eye.z + reach);
  std::vector<std::pair<double, TileKey>> near;
  for (std::int64_t z = lo.z; z <= hi.z; ++z) {
    for (std::int64_t x = lo.x; x <= hi.x; ++x) {
      const double d = lodDistance(p, {0, x, z}, eye, h);
      if (d >= inner && d <= reach) near.emplace_back(d, TileKey{kForestLevel, x, z});
    }
  }
  std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& n : near) w.bestFirst.push_back(n.second);
  const TerrainParams params = p;
  w.keep = [params, eye, h, inner, reach, size](const TileKey& k) {
    const double d = lodDistance(params, {0, k.x, k.z}, eye, h);
    return d >= inner - size && d <= reach + 2.0 * size;
  };
  return w;
}

TerrainChanges TerrainPipeline::update(const glm::dvec3& focus, const glm::dvec3& viewDir, const TerrainBudget& budget) {
  const auto start = std::chrono::steady_clock::now();
  TerrainChanges changes;
  changes.dropAll = std::exchange(first_, false);
  const double above = eyeHeight(focus);
  if (range_.lod) {
    const LodSelection selection = select(focus, above, nullptr);  // every direction: turning shows no holes
    auto keep = std::make_shared<std::unordered_set<TileKey, TileKeyHash>>(selection.wanted.begin(), selection.wanted.end());
    streamer_.update(WantedTiles{selection.wanted, [keep](const TileKey& k) { return keep->count(k) > 0; }});
  } else {
    streamer_.update(focus, viewDir);
  }
  forests_.update(wantedForests(focus, above));
  changes.evictions = streamer_.takeEvictions();
  for (const TileKey& key : forests_.takeEvictions()) changes.evictions.push_back(key);
  // Built tiles that left the wanted set while waiting for the upload budget go now.
  built_.erase(std::remove_if(built_.begin(), built_.end(), [&](const auto& m) { return !streamerOf(m->key).isInFlight(m->key); }),
               built_.end());

  // Keep the build queue short so priorities follow the flight, yet long enough that no
  // builder waits within a frame (a worker builds a tile of 33 x 33 vertices in about 0.1 ms),
  // or, while the first view fills, a first view's worth (a few hundred tiles: a fraction of a
  // second, with the coarsest first). Built on this thread: as many as the frame's budget may
  // build (a tile in about 0.5 ms at worst).
  constexpr std::size_t kFillingQueue = 512;
  const std::size_t target =
      builder_.workers() > 0
          ? static_cast<std::size_t>(builder_.workers()) * 32 + 16 + (budget.filling ? kFillingQueue : 0)
          : 48 + static_cast<std::size_t>(std::max(budget.buildSecondsPerFrame * 2000.0, static_cast<double>(budget.buildTilesPerFrame)));
  const std::size_t queued = builder_.queued();
  if (queued < target) {
    // The terrain first; the forests with the room it leaves.
    std::vector<TileKey> requests = streamer_.takeRequests(target - queued);
    if (requests.size() < target - queued) {
      for (const TileKey& key : forests_.takeRequests(target - queued - requests.size())) requests.push_back(key);
    }
    for (const TileKey& key : requests) builder_.submit(key);
  }
  if (builder_.workers() == 0) builder_.buildOnCaller(budget.buildSecondsPerFrame, budget.buildTilesPerFrame);
  for (auto& mesh : builder_.collect()) built_.push_back(std::move(mesh));

  // Hand over the coarsest, then nearest few; a tile no longer wanted is dropped here.
  const auto distance2 = [&](const std::unique_ptr<TileMesh>& m) {
    const double dx = m->origin.x - focus.x, dz = m->origin.z - focus.z;
    return dx * dx + dz * dz;
  };
  std::sort(built_.begin(), built_.end(), [&](const auto& a, const auto& b) {
    if (a->key.level != b->key.level) return a->key.level > b->key.level;
    return distance2(a) < distance2(b);
  });
  // The forests' tiles (last in that order) hold no vertices: the budget is the terrain's.
  std::size_t taken = 0;
  int terrainUploads = 0;
  for (; taken < built_.size(); ++taken) {
    std::unique_ptr<TileMesh>& mesh = built_[taken];
    const bool forest = mesh->key.level == kForestLevel;
    if (!forest && terrainUploads >= budget.uploadsPerFrame) break;
    if (streamerOf(mesh->key).accept(mesh->key, mesh->minHeight, mesh->maxHeight)) {
      terrainUploads += !forest;
      changes.uploads.push_back(std::move(mesh));
    }
  }
  built_.erase(built_.begin(), built_.begin() + static_cast<std::ptrdiff_t>(taken));
  lastUpdateMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return changes;
}

double TerrainPipeline::eyeHeight(const glm::dvec3& eye) const {
  return std::max(0.0, eye.y - std::max(terrain_->heightAt(eye.x, eye.z), 0.0));
}

LodSelection TerrainPipeline::select(const glm::dvec3& eye, double heightAboveGround, const Frustum* frustum) const {
  LodQuery q;
  q.eye = eye;
  q.eyeHeight = heightAboveGround;
  q.viewMetres = streamer_.range().loadMetres;
  q.frustum = frustum;
  q.ready = [this](const TileKey& k, float& lo, float& hi) { return streamer_.readyHeights(k, lo, hi); };
  return selectLod(terrain_->params(), lod_, q);
}

TerrainDrawList TerrainPipeline::drawList(const Camera& camera) const {
  return drawList(camera, Frustum(camera.projectionMatrix() * camera.rotationViewMatrix()));
}

TerrainDrawList TerrainPipeline::drawList(const Camera& camera, const Frustum& frustum) const {
  TerrainDrawList out;
  if (range_.lod) {
    const double h = eyeHeight(camera.position);
    LodSelection selection = select(camera.position, h, &frustum);
    out.patches = std::move(selection.draw);
    out.complete = selection.complete;
    out.eyeHeight = static_cast<float>(h);
    return out;
  }
  out.complete = pendingTiles() == 0;  // one level: whole once every wanted tile is in
  streamer_.forEachReady([&](const TileKey& key, float minHeight, float maxHeight) {
    const float size = static_cast<float>(tileSize(terrain_->params(), key.level));
    const glm::vec3 offset = camera.relative(tileOrigin(terrain_->params(), key));  // double, then float
    // Water is drawn flat at sea level, so a tile's box reaches at least y = 0.
    const glm::vec3 lo = offset + glm::vec3(0.0f, std::min(minHeight, 0.0f), 0.0f);
    const glm::vec3 hi = offset + glm::vec3(size, std::max(maxHeight, 0.0f), size);
    if (frustum.intersects(lo, hi)) out.patches.push_back({key, kNoMorphStart, kNoMorphEnd});
  });
  return out;
}

int TerrainPipeline::missingAhead(const glm::dvec3& focus, const glm::dvec3& dir, double metres) const {
  const double len = std::sqrt(dir.x * dir.x + dir.z * dir.z);
  if (len < 1e-9 || !(metres > 0.0)) return 0;
  const double step = tileSize(terrain_->params(), 0) * 0.5;
  const int steps = static_cast<int>(std::min(metres, streamer_.range().unloadMetres) / step);
  const int top = range_.lod ? lodTopLevel(lod_, streamer_.range().loadMetres) : 0;
  const double h = eyeHeight(focus);  // the level of detail's view is measured with it
  int missing = 0;
  for (int i = 0; i <= steps; ++i) {
    const double d = i * step, x = focus.x + dir.x / len * d, z = focus.z + dir.z / len * d;
    if (range_.lod && d * d + h * h > streamer_.range().loadMetres * streamer_.range().loadMetres) break;  // beyond the view
    bool covered = false;
    for (int level = 0; level <= top && !covered; ++level) covered = streamer_.isReady(tileAt(terrain_->params(), x, z, level));
    missing += !covered;
  }
  return missing;
}

TerrainBudget terrainBudgetAfter(double lastFrameSeconds, bool filling) {
  TerrainBudget b;
  const double share = std::clamp((filling ? 1.0 : 0.2) * lastFrameSeconds, b.buildSecondsPerFrame, 0.25);
  b.buildSecondsPerFrame = std::isfinite(share) ? share : b.buildSecondsPerFrame;
  if (filling) b.uploadsPerFrame = 1 << 20;
  b.filling = filling;
  return b;
}

}  // namespace sky
