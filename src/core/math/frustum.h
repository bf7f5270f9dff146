// View frustum planes from a view-projection matrix (Gribb-Hartmann), for culling tiles.
// Works in camera-relative space: boxes are given as offsets from the camera.
#pragma once

#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace sky {

class Frustum {
 public:
  explicit Frustum(const glm::mat4& viewProjection);
  // False only when the axis-aligned box [lo, hi] is entirely outside one plane.
  bool intersects(const glm::vec3& lo, const glm::vec3& hi) const;

  // What this volume sweeps moving along `direction` without end (an open volume holding it):
  // only the planes that moving along `direction` never leaves. A shadow's casters: the
  // receivers' volume swept toward the sun.
  Frustum sweptAlong(const glm::vec3& direction) const;
  // The intersection of the two: the planes of both.
  Frustum operator&(const Frustum& other) const;
  int planeCount() const { return count_; }

 private:
  Frustum() = default;
  std::array<glm::vec4, 12> planes_{};  // ax + by + cz + d >= 0 inside
  int count_ = 0;
};

}  // namespace sky
