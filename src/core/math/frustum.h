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

 private:
  std::array<glm::vec4, 6> planes_;  // ax + by + cz + d >= 0 inside
};

}  // namespace sky
