// What the terrain pipeline (terrain_pipeline.h) hands the render layer each frame: the
// render layer's whole view of streaming (the changes, then the draw list), with no threads
// or builders in it.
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

// One patch the renderer draws: a tile and where its vertices morph (metres, lod_selection.h).
struct DrawPatch {
  TileKey key;
  float morphStart = 0.0f, morphEnd = 0.0f;
};
// A morph range that is never reached: the patch is drawn at its own heights (LOD off).
inline constexpr float kNoMorphStart = 1e30f, kNoMorphEnd = 2e30f;

// What to draw this frame: the patches with their morph ranges, and the eye's height above
// the ground under it (the morph's distance includes it; lod_selection.h).
struct TerrainDrawList {
  std::vector<DrawPatch> patches;
  float eyeHeight = 0.0f;  // metres
  bool complete = false;   // the patches cover the whole view, at some level: no hole
};

}  // namespace sky
