#include "app/shadow_pass.h"

#include <algorithm>

namespace sky {

void ShadowPass::cast(const Camera& camera, const glm::vec3& sun, ShadowQuality q, const TerrainPipeline& terrain) {
  quality = q;
  const double casterTop = std::max(kHighestGround, camera.position.y + 50.0);  // the plane too, however high
  setup = shadowCascades(camera, glm::dvec3(sun), shadowConfig(quality), casterTop);
  casters.clear();
  for (const ShadowCascade& c : setup.cascades) casters.push_back(terrain.drawList(camera, c.casters));
}

}  // namespace sky
