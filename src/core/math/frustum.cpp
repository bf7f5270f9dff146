#include "core/math/frustum.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace sky {

Frustum::Frustum(const glm::mat4& m) {
  const glm::mat4 t = glm::transpose(m);  // rows of m
  planes_ = {t[3] + t[0], t[3] - t[0], t[3] + t[1], t[3] - t[1], t[3] + t[2], t[3] - t[2]};
  for (glm::vec4& p : planes_) p /= glm::length(glm::vec3(p));
}

bool Frustum::intersects(const glm::vec3& lo, const glm::vec3& hi) const {
  for (const glm::vec4& p : planes_) {
    // The box corner furthest along the plane normal.
    const glm::vec3 v(p.x >= 0 ? hi.x : lo.x, p.y >= 0 ? hi.y : lo.y, p.z >= 0 ? hi.z : lo.z);
    if (p.x * v.x + p.y * v.y + p.z * v.z + p.w < 0.0f) return false;
  }
  return true;
}

}  // namespace sky
