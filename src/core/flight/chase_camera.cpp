#include "core/flight/chase_camera.h"

#include <cmath>  // exp, isfinite

namespace sky {

ChaseCamera::ChaseCamera(ChaseCameraParams params) : params_(params) {}

glm::dvec3 ChaseCamera::idealPosition(const glm::dvec3& planePos, const glm::dvec3& planeFront,
                                      const glm::dvec3& planeUp) const {
  if (mode_ == ViewMode::Cockpit) return planePos + planeUp * params_.cockpitEyeHeight;
  return planePos - planeFront * params_.distance + planeUp * params_.height;
}

void ChaseCamera::update(const glm::dvec3& planePos, const glm::dvec3& planeFront,
                         const glm::dvec3& planeUp, double dt, const GroundQuery& ground) {
  if (mode_ == ViewMode::Cockpit) {
    snapTo(planePos, planeFront, planeUp, ground);  // a cockpit has no lag
    return;
  }
  const double t = std::isfinite(dt) && dt > 0.0 ? dt : 0.0;
  const double follow = 1.0 - std::exp(-params_.positionSharpness * t);
  const double turn = 1.0 - std::exp(-params_.rotationSharpness * t);
  position_ = glm::mix(position_, idealPosition(planePos, planeFront, planeUp), follow);
  setDirection(glm::mix(front_, planeFront, turn), glm::mix(up_, planeUp, turn));
  keepAboveSurface(ground);
}

void ChaseCamera::snapTo(const glm::dvec3& planePos, const glm::dvec3& planeFront,
                         const glm::dvec3& planeUp, const GroundQuery& ground) {
  position_ = idealPosition(planePos, planeFront, planeUp);
  setDirection(planeFront, planeUp);
  keepAboveSurface(ground);
}

void ChaseCamera::setDirection(const glm::dvec3& front, const glm::dvec3& up) {
  // Blending two opposite directions passes through zero: keep the last front then.
  const double frontLength = glm::length(front);
  if (frontLength > 1e-9) front_ = front / frontLength;

  // Re-orthogonalise up; if it lines up with front (looking straight up or down), fall
  // back to the previous up, then to any world axis across front.
  const glm::dvec3 candidates[] = {up, up_, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};
  for (const glm::dvec3& candidate : candidates) {
    const glm::dvec3 across = candidate - front_ * glm::dot(candidate, front_);
    const double length = glm::length(across);
    if (length > 1e-6) {
      up_ = across / length;
      return;
    }
  }
}

void ChaseCamera::keepAboveSurface(const GroundQuery& ground) {
  const double lowest = surfaceHeight(ground, position_.x, position_.z) + params_.groundClearance;
  if (position_.y < lowest) position_.y = lowest;
}

}  // namespace sky
