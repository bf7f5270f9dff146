// How far the world reaches, and everything that follows from it, in metres: which tiles are
// loaded and which are freed, where the fog (or the world's edge) starts and ends, where the far plane is. One
// policy for the streamer, the renderer's fog and the camera.
#pragma once

#include "core/terrain/terrain.h"

namespace sky {

// The view distances the streamer serves: 2 to 24 tiles of the finest level, or with the
// quadtree level of detail (lod_selection.h) up to 100 km.
inline constexpr double kMinViewMetres = 512.0;
inline constexpr double kMaxViewMetres = 6144.0;
inline constexpr double kMaxLodViewMetres = 100000.0;
// The longest view of a mode: the one limit the settings, the HUD and the streamer obey.
inline double maxViewMetres(bool lod) { return lod ? kMaxLodViewMetres : kMaxViewMetres; }

struct ViewRange {
  double loadMetres = 2048.0;    // tiles whose centre is within this (+ half a tile) are loaded
  double unloadMetres = 2560.0;  // and freed beyond this, a margin further, so none flickers
  double fogStart = 0.0, fogEnd = 0.0;  // metres from the camera (--air fog)
  // --air scattering: the aerial perspective is the haze; over this band the terrain blends into
  // the sky behind it, which it nearly matches by then, so the loaded edge is never seen.
  double edgeStart = 0.0, edgeEnd = 0.0;
  double farPlane = 0.0;                // metres
  bool lod = false;  // the quadtree level of detail serves the view, not a circle of tiles
};

// `viewMetres` is clamped to [kMinViewMetres, maxViewMetres(lod)]. Fog settings of 0 follow the
// view distance: the fog ends before the loaded edge, so the world's edge is never seen.
ViewRange viewRangeFor(const TerrainParams& terrain, double viewMetres, double fogStartSetting = 0.0,
                       double fogEndSetting = 0.0, bool lod = false);

}  // namespace sky
