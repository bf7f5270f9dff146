// Evidence that streaming keeps up, for the stats (core/report/frame_report.h): the frame whose
// view first had every wanted tile drawn, the first frame with no hole in view at any level (and
// a person's seconds from the world's start to it), and once the first view has loaded, the
// worst main-thread time spent on terrain in a frame and the frames with a hole on the ground
// track ahead (up to where the fog has nearly hidden the terrain).
#pragma once

#include "core/flight/flight_model.h"
#include "core/report/frame_report.h"
#include "core/terrain/terrain_pipeline.h"

namespace sky {

class StreamingWatch {
 public:
  // A new terrain began at `seconds` (a person's clock).
  void restart(double seconds);
  // After the terrain's update in the frame after `framesDrawn`, with the plane at `plane`.
  void afterUpdate(const TerrainPipeline& terrain, long long framesDrawn, const FlightState& plane, double aheadMetres);
  // The frame's draw list: `complete` when it has no hole at any level.
  void drawList(bool complete, long long framesDrawn, double seconds);
  void report(FrameReport& r) const;
  bool covered() const { return coveredFrame_ != 0; }  // the view has been whole since the restart

 private:
  bool warm_ = false;  // the first view has loaded
  double worstMs_ = 0.0;
  long long holeFrames_ = 0;
  long long loadedFrame_ = 0, coveredFrame_ = 0;
  double coveredSeconds_ = 0.0, startSeconds_ = 0.0;
};

}  // namespace sky
