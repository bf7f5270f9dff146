#include "core/report/frame_report.h"

namespace sky {

std::string toJson(const FrameReport& r) {
  JsonObject o;
  o.add("frames", r.frames)
      .add("meanFrameMs", r.meanFrameMs)
      .add("worstFrameMs", r.worstFrameMs)
      .add("recentFrameMs", r.recent.fps > 0.0 ? 1000.0 / r.recent.fps : 0.0)  // about the last second
      .add("renderer", r.renderer)
      .add("width", r.width)
      .add("height", r.height)
      .add("seed", static_cast<long long>(r.seed))
      .add("terrain", r.terrain)
      .add("flight", r.flight)
      .add("hudLayout", r.hudLayout)
      .addArray("hudRect", r.hudRect)
      .add("touchScreen", r.touchScreen)
      .add("timeOfDay", r.timeOfDay)
      .add("simTime", r.simTime)
      .addArray("position", {r.position.x, r.position.y, r.position.z})
      .add("speed", r.speed)
      .add("headingDeg", r.headingDeg)
      .add("pitchDeg", r.pitchDeg)
      .add("rollDeg", r.rollDeg)
      .add("verticalSpeed", r.verticalSpeed)
      .add("throttle", r.throttle)
      .add("groundHeight", r.groundHeight)
      .add("angleOfAttackDeg", r.angleOfAttackDeg)
      .add("stalled", r.stalled)
      .add("stallWarning", r.stallWarning)
      .add("crashed", r.crashed)
      .add("paused", r.paused)
      .add("view", r.cockpit ? "cockpit" : "chase")
      .add("workers", r.workers)
      .add("tiles", r.tiles)
      .add("pendingTiles", r.pendingTiles)
      .add("worstTerrainMs", r.worstTerrainMs)
      .add("holeFrames", r.holeFrames)
      .add("loadedFrame", r.loadedFrame)
      .add("coveredFrame", r.coveredFrame)
      .add("coveredSeconds", r.coveredSeconds)
      .add("drawCalls", r.drawCalls)
      .add("triangles", r.triangles)
      .add("terrainMB", r.terrainMB)
      .add("lod", r.lod)
      .add("detail", r.detail)
      .add("air", r.air)
      .add("shadows", r.shadows)
      .add("shadowCascades", r.shadowCascades)
      .add("shadowDrawCalls", r.shadowDrawCalls)
      .addArray("shadowPatches", std::vector<double>(r.shadowPatches.begin(), r.shadowPatches.end()))
      .add("airSetupMs", r.airSetupMs)
      .add("airBakeMs", r.airBakeMs)
      .add("airBakes", r.airBakes)
      .add("airAltitude", r.airAltitude)
      .add("patches", r.patches())
      .addArray("patchesPerLevel", std::vector<double>(r.patchesPerLevel.begin(), r.patchesPerLevel.end()))
      .addArray("cameraPosition", {r.cameraPosition.x, r.cameraPosition.y, r.cameraPosition.z});
  return o.str();
}

}  // namespace sky
