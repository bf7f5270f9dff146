#include "core/math/camera.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace sky {

glm::dmat4 lookAtMatrix(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& worldUp) {
  const glm::dvec3 f = glm::normalize(target - eye);
  const glm::dvec3 r = glm::normalize(glm::cross(f, worldUp));
  const glm::dvec3 u = glm::cross(r, f);
  glm::dmat4 m(1.0);  // GLM is column-major: m[column][row]
  m[0][0] = r.x;  m[1][0] = r.y;  m[2][0] = r.z;
  m[0][1] = u.x;  m[1][1] = u.y;  m[2][1] = u.z;
  m[0][2] = -f.x; m[1][2] = -f.y; m[2][2] = -f.z;
  m[3][0] = -glm::dot(r, eye);
  m[3][1] = -glm::dot(u, eye);
  m[3][2] = glm::dot(f, eye);
  return m;
}

glm::mat4 perspectiveMatrix(float fovY, float aspect, float n, float f) {
  const float t = std::tan(fovY * 0.5f);
  glm::mat4 m(0.0f);
  m[0][0] = 1.0f / (aspect * t);
  m[1][1] = 1.0f / t;
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = -1.0f;
  m[3][2] = -(2.0f * f * n) / (f - n);
  return m;
}

void Camera::lookAlong(const glm::dvec3& direction, const glm::dvec3& upHint) {
  front = glm::normalize(direction);
  glm::dvec3 r = glm::cross(front, upHint);
  if (glm::dot(r, r) < 1e-12) r = glm::cross(front, worldUp);  // looking straight along the hint
  if (glm::dot(r, r) < 1e-12) r = glm::dvec3(0.0, 0.0, 1.0);
  right = glm::normalize(r);
  up = glm::normalize(glm::cross(right, front));
}

glm::dmat4 Camera::viewMatrix() const { return lookAtMatrix(position, position + front, up); }

glm::mat4 Camera::rotationViewMatrix() const {
  return glm::mat4(lookAtMatrix(glm::dvec3(0.0), front, up));
}

glm::mat4 Camera::projectionMatrix() const {
  return perspectiveMatrix(fovY, aspect, nearPlane, farPlane);
}

}  // namespace sky
