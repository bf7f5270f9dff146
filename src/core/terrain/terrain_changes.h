// What the terrain pipeline (terrain_pipeline.h) hands the render layer each frame: the
// render layer's whole view of streaming, with no threads or builders in it.
#pragma once

#include <memory>
#include <vector>

#include "core/terrain/terrain.h"

namespace sky {

// What the render layer must do this frame, in this order.
struct TerrainChanges {
  bool dropAll = false;               // a new pipeline: forget every tile held before
  std::vector<TileKey> evictions;     // free these
  std::vector<std::unique_ptr<TileMesh>> uploads;  // then upload these (nearest first)
};

}  // namespace sky
