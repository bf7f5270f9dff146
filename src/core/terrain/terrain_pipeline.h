// The terrain around the viewer, with no GL in it: the streamer decides which tiles should
// exist, the builder makes their meshes off the main thread (or time-sliced on it), and each
// frame the pipeline hands the render layer what to upload and what to evict, nearest first
// within a budget, and the list of tiles to draw. The render layer is a cache keyed by tile.
// The view range chooses the streamer's policy: a circle of finest tiles, or (range.lod) the
// quadtree level of detail (lod_selection.h), coarse levels first.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "core/math/camera.h"
#include "core/terrain/terrain.h"
#include "core/terrain/lod_selection.h"
#include "core/terrain/terrain_changes.h"
#include "core/terrain/tile_builder.h"
#include "core/terrain/tile_streamer.h"
#include "core/terrain/view_range.h"

namespace sky {

struct TerrainBudget {
  // Time-sliced building (no worker threads): this long a frame, and at least buildTilesPerFrame
  // tiles (0 seconds: exactly that many).
  double buildSecondsPerFrame = 0.004;
  int buildTilesPerFrame = 1;
  int uploadsPerFrame = 64;  // tiles of 33 x 33 vertices (17 KB of texels each): about 1 MB a frame
  // The view has not been whole yet: the workers are given a first view's worth at once (in the
  // order of its priority), not a frame's, so slow frames do not hold them back.
  bool filling = false;
};

// The budget for a frame after one that took `lastFrameSeconds` (a person's clock): where frames
// are slow (a software renderer draws one in half a second) 4 ms of building a frame would take
// a minute to fill the view, so time-sliced building takes a share of the last frame's time:
// as long again until the view has first been whole (`filling`: the start, a new world), with
// the uploads unbounded and the workers' queue long, then a fifth; never less than the default, never
// more than a quarter of a second.
TerrainBudget terrainBudgetAfter(double lastFrameSeconds, bool filling);

class TerrainPipeline {
 public:
  // `workers` = 0: tiles are built on the caller within TerrainBudget::buildSecondsPerFrame.
  TerrainPipeline(std::uint32_t seed, const ViewRange& range, int workers, const TerrainParams& params = {});

  // One frame's work. The render layer must apply the changes, exactly once: from here on the
  // uploaded tiles count as live.
  [[nodiscard]] TerrainChanges update(const glm::dvec3& focus, const glm::dvec3& viewDir, const TerrainBudget& budget);

  // The ready tiles whose bounds (with the sea surface) the camera's frustum can see; with the
  // level of detail, the selection's patches (never morphing without it).
  TerrainDrawList drawList(const Camera& camera) const;
  // The same patches (the camera's levels and morph, so the surface is the one it sees), culled
  // instead by `cull`, in camera-relative positions: a shadow cascade's casters.
  TerrainDrawList drawList(const Camera& camera, const Frustum& cull) const;

  // The forests beyond the finest patches (terrain.h's kForestLevel tiles, with TerrainParams::trees
  // and the level of detail): finest tiles' forests alone, from where the finest patches may end
  // (half the finest level's range) to `metres` (distance as the level of detail measures it);
  // 0, as at the start: none. Takes effect at the next update.
  void setForestReach(double metres) { forestReach_ = metres; }
  std::size_t forestTiles() const { return forests_.liveCount(); }

  const Terrain& terrain() const { return *terrain_; }
  // For what must outlive this pipeline (the height query of a flight).
  std::shared_ptr<const Terrain> sharedTerrain() const { return terrain_; }
  std::size_t liveTiles() const { return streamer_.liveCount(); }  // handed to the render layer
  // Wanted but not drawable yet: not requested, being built, or waiting to be uploaded.
  // The forests' tiles count too: a view is not whole while its far trees are missing.
  std::size_t pendingTiles() const {
    return streamer_.inFlightCount() + streamer_.wantedMissingCount() + forests_.inFlightCount() + forests_.wantedMissingCount();
  }
  bool isReady(const TileKey& key) const { return streamer_.isReady(key); }
  double lastUpdateMs() const { return lastUpdateMs_; }  // main-thread time spent in update()
  // Points not covered by a ready tile along the ground track from `focus` up to `metres`
  // ahead (at most the unload distance, or the view with the level of detail): holes a
  // person flying that way would see.
  int missingAhead(const glm::dvec3& focus, const glm::dvec3& dir, double metres) const;

 private:
  double eyeHeight(const glm::dvec3& eye) const;  // above the ground (or sea) under it, >= 0
  LodSelection select(const glm::dvec3& eye, double heightAboveGround, const Frustum* frustum) const;
  WantedTiles wantedForests(const glm::dvec3& eye, double heightAboveGround) const;
  TileStreamer& streamerOf(const TileKey& key) { return key.level == kForestLevel ? forests_ : streamer_; }

  std::shared_ptr<const Terrain> terrain_;
  ViewRange range_;  // as asked; the streamer serves its bounded copy
  LodParams lod_;
  TileStreamer streamer_;
  TileStreamer forests_;  // the kForestLevel tiles
  double forestReach_ = 0.0;
  TileBuilder builder_;
  std::vector<std::unique_ptr<TileMesh>> built_;  // waiting for the upload budget
  bool first_ = true;
  double lastUpdateMs_ = 0.0;
};

}  // namespace sky
