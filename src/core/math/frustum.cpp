#include "core/math/frustum.h"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace sky {

Frustum::Frustum(const glm::mat4& m) {
  const glm::mat4 t = glm::transpose(m);  // rows of m
  const glm::vec4 rows[6] = {t[3] + t[0], t[3] - t[0], t[3] + t[1], t[3] - t[1], t[3] + t[2], t[3] - t[2]};
  for (const glm::vec4& p : rows) planes_[static_cast<std::size_t>(count_++)] = p / glm::length(glm::vec3(p));
}

bool Frustum::intersects(const glm::vec3& boxLo, const glm::vec3& boxHi) const {
  glm::vec3 lo = boxLo, hi = boxHi;
  if (sweep_ != glm::vec3(0.0f)) {  // the box's sweep down to the floor, as its bounding box
    const glm::vec3 reach = sweep_ * std::max(boxHi.y - sweepFloor_, 0.0f);
    lo = glm::min(boxLo, boxLo + reach);
    hi = glm::max(boxHi, boxHi + reach);
  }
  for (int i = 0; i < count_; ++i) {
    const glm::vec4& p = planes_[static_cast<std::size_t>(i)];
    // The box corner furthest along the plane normal.
    const glm::vec3 v(p.x >= 0 ? hi.x : lo.x, p.y >= 0 ? hi.y : lo.y, p.z >= 0 ? hi.z : lo.z);
    if (p.x * v.x + p.y * v.y + p.z * v.z + p.w < 0.0f) return false;
  }
  return true;
}

Frustum Frustum::operator&(const Frustum& other) const {
  Frustum out = *this;
  for (int i = 0; i < other.count_ && out.count_ < static_cast<int>(out.planes_.size()); ++i) {
    out.planes_[static_cast<std::size_t>(out.count_++)] = other.planes_[static_cast<std::size_t>(i)];
  }
  return out;
}

Frustum Frustum::above(float floor) const {
  Frustum out = *this;
  if (out.count_ < static_cast<int>(out.planes_.size())) out.planes_[static_cast<std::size_t>(out.count_++)] = {0.0f, 1.0f, 0.0f, -floor};
  return out;
}

Frustum Frustum::sweepingBoxes(const glm::vec3& direction, float floor) const {
  Frustum out = *this;
  out.sweep_ = direction.y < -1e-6f ? direction / -direction.y : glm::vec3(0.0f);  // a metre down per metre
  out.sweepFloor_ = floor;
  return out;
}

}  // namespace sky
