#include "core/terrain/view_range.h"

#include <algorithm>
#include <cmath>

namespace sky {

ViewRange viewRangeFor(const TerrainParams& terrain, double viewMetres, double fogStartSetting, double fogEndSetting,
                        bool lod) {
  const double view =
      std::isfinite(viewMetres) ? std::clamp(viewMetres, kMinViewMetres, maxViewMetres(lod)) : kMinViewMetres;
  ViewRange r;
  r.lod = lod;
  r.loadMetres = view;
  r.unloadMetres = view + 2.0 * tileSize(terrain, 0);
  r.fogEnd = fogEndSetting > 0.0 ? fogEndSetting : view * 0.92;
  r.fogStart = fogStartSetting > 0.0 ? std::min(fogStartSetting, r.fogEnd - 1.0) : r.fogEnd * 0.38;
  r.edgeEnd = view * 0.92;
  r.edgeStart = view * 0.5;
  r.farPlane = view * 1.1;
  return r;
}

}  // namespace sky
