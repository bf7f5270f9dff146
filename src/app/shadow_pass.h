// This frame's shadows (--shadows, auto resolved for the target): the sun's cascades for the
// camera (core/sky/shadow_cascades.h) and the terrain each cascade's light sees, which the
// renderer's shadow pass draws.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "core/math/camera.h"
#include "core/report/frame_report.h"
#include "core/sky/shadow_cascades.h"
#include "core/terrain/terrain_pipeline.h"

namespace sky {

struct ShadowPass {
  ShadowQuality quality = ShadowQuality::Off;  // the setting, auto resolved
  ShadowSetup setup;                           // this frame's cascades
  std::vector<TerrainDrawList> casters;        // and the terrain each one's light sees

  void cast(const Camera& camera, const glm::vec3& sun, ShadowQuality quality, const TerrainPipeline& terrain);
};

}  // namespace sky
