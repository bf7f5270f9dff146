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

  // The intersection of the two: the planes of both (at most 12 in all).
  Frustum operator&(const Frustum& other) const;
  // This volume less what lies below y = `floor` (camera-relative metres).
  Frustum above(float floor) const;
  // Boxes are then tested as they sweep along `direction` (unit, downward) until their top is at
  // `floor`: a shadow's casters, whose box swept along the sunlight down to the lowest receiver
  // meets the receivers' volume. A box lower than the floor is tested as it is.
  Frustum sweepingBoxes(const glm::vec3& direction, float floor) const;
  int planeCount() const { return count_; }

 private:
  Frustum() = default;
  std::array<glm::vec4, 12> planes_{};  // ax + by + cz + d >= 0 inside
  int count_ = 0;
  glm::vec3 sweep_{0.0f};  // per metre of height above sweepFloor_
  float sweepFloor_ = 0.0f;
};

}  // namespace sky
