// How far the world reaches, and everything that follows from it, in metres: which tiles are
// loaded and which are freed, where the fog starts and ends, where the far plane is. One
// policy for the streamer, the renderer's fog and the camera.
#pragma once

#include "core/terrain/terrain.h"

namespace sky {

// The view distances the streamer serves (2 to 24 tiles of the finest level).
inline constexpr double kMinViewMetres = 512.0;
inline constexpr double kMaxViewMetres = 6144.0;

struct ViewRange {
  double loadMetres = 2048.0;    // tiles whose centre is within this (+ half a tile) are loaded
  double unloadMetres = 2560.0;  // and freed beyond this, a margin further, so none flickers
  double fogStart = 0.0, fogEnd = 0.0;  // metres from the camera
  double farPlane = 0.0;                // metres
};

// `viewMetres` is clamped to [kMinViewMetres, kMaxViewMetres]. Fog settings of 0 follow the
// view distance: the fog ends before the loaded edge, so the world's edge is never seen.
ViewRange viewRangeFor(const TerrainParams& terrain, double viewMetres, double fogStartSetting = 0.0,
                       double fogEndSetting = 0.0);

}  // namespace sky
