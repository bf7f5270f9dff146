#include "core/math/frustum.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace sky {

Frustum::Frustum(const glm::mat4& m) {
  const glm::mat4 t = glm::transpose(m);  // rows of m
  const glm::vec4 rows[6] = {t[3] + t[0], t[3] - t[0], t[3] + t[1], t[3] - t[1], t[3] + t[2], t[3] - t[2]};
  for (const glm::vec4& p : rows) planes_[static_cast<std::size_t>(count_++)] = p / glm::length(glm::vec3(p));
}

bool Frustum::intersects(const glm::vec3& lo, const glm::vec3& hi) const {
  for (int i = 0; i < count_; ++i) {
    const glm::vec4& p = planes_[static_cast<std::size_t>(i)];
    // The box corner furthest along the plane normal.
    const glm::vec3 v(p.x >= 0 ? hi.x : lo.x, p.y >= 0 ? hi.y : lo.y, p.z >= 0 ? hi.z : lo.z);
    if (p.x * v.x + p.y * v.y + p.z * v.z + p.w < 0.0f) return false;
  }
  return true;
}

Frustum Frustum::sweptAlong(const glm::vec3& direction) const {
  Frustum out;
  for (int i = 0; i < count_; ++i) {
    const glm::vec4& p = planes_[static_cast<std::size_t>(i)];
    if (glm::dot(glm::vec3(p), direction) >= 0.0f) out.planes_[static_cast<std::size_t>(out.count_++)] = p;
  }
  return out;
}

Frustum Frustum::operator&(const Frustum& other) const {
  Frustum out = *this;
  for (int i = 0; i < other.count_ && out.count_ < static_cast<int>(out.planes_.size()); ++i) {
    out.planes_[static_cast<std::size_t>(out.count_++)] = other.planes_[static_cast<std::size_t>(i)];
  }
  return out;
}

}  // namespace sky
