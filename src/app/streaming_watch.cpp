#include "app/streaming_watch.h"

#include <algorithm>

namespace sky {

void StreamingWatch::restart(double seconds) {
  warm_ = false;
  loadedFrame_ = 0;
  coveredFrame_ = 0;
  startSeconds_ = seconds;
}

void StreamingWatch::afterUpdate(const TerrainPipeline& terrain, long long framesDrawn, const FlightState& plane,
                                 double aheadMetres) {
  if (!warm_) {
    warm_ = terrain.pendingTiles() == 0;
    if (warm_) loadedFrame_ = framesDrawn + 1;  // this frame, drawn with every wanted tile
    return;
  }
  worstMs_ = std::max(worstMs_, terrain.lastUpdateMs());
  holeFrames_ += terrain.missingAhead(plane.position, plane.front(), aheadMetres) > 0;
}

void StreamingWatch::drawList(bool complete, long long framesDrawn, double seconds) {
  if (coveredFrame_ != 0 || !complete) return;
  coveredFrame_ = framesDrawn + 1;  // this frame
  coveredSeconds_ = seconds - startSeconds_;
}

void StreamingWatch::report(FrameReport& r) const {
  r.worstTerrainMs = worstMs_;
  r.holeFrames = holeFrames_;
  r.loadedFrame = loadedFrame_;
  r.coveredFrame = coveredFrame_;
  r.coveredSeconds = coveredSeconds_;
}

}  // namespace sky
