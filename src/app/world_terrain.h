// Wires terrain streaming together: the streamer decides, the builder builds off the main
// thread (or time-sliced), and finished tiles are uploaded within a per-frame budget,
// nearest first.
#pragma once

#include <memory>
#include <vector>

#include "core/terrain/terrain.h"
#include "core/terrain/tile_builder.h"
#include "core/terrain/tile_streamer.h"
#include "render/terrain_renderer.h"

namespace sky {

struct TerrainBudget {
  double buildSecondsPerFrame = 0.004;  // time-sliced building (no worker threads)
  int uploadsPerFrame = 6;
};

class WorldTerrain {
 public:
  WorldTerrain(std::uint32_t seed, const StreamParams& stream, int workers, TerrainRenderer& renderer);

  void update(const glm::dvec3& focus, const glm::dvec3& viewDir, const TerrainBudget& budget);
  const Terrain& terrain() const { return *terrain_; }
  std::shared_ptr<const Terrain> terrainPtr() const { return terrain_; }
  std::size_t liveTiles() const { return renderer_.tileCount(); }  // on the GPU
  // Wanted but not drawable yet: not requested, being built, or waiting to be uploaded.
  std::size_t pendingTiles() const {
    return streamer_.inFlightCount() + streamer_.wantedMissingCount() + uploads_.size();
  }
  TileKey centreTile() const { return streamer_.centre(); }
  double lastUpdateMs() const { return lastUpdateMs_; }  // main-thread time spent in update()
  // Tiles not ready along the ground track from `focus` to `metres` ahead: holes a person
  // flying that way would see.
  int missingAhead(const glm::dvec3& focus, const glm::dvec3& dir, double metres) const;

 private:
  std::shared_ptr<const Terrain> terrain_;
  TileStreamer streamer_;
  TileBuilder builder_;
  TerrainRenderer& renderer_;
  std::vector<std::unique_ptr<TileMesh>> uploads_;  // built, waiting for the upload budget
  glm::dvec3 focus_{0.0};
  double lastUpdateMs_ = 0.0;
};

}  // namespace sky
