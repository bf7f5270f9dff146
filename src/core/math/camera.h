// The camera: position and front/up/right vectors, with the textbook LookAt and perspective
// matrices. Rendering is camera-relative: the GPU gets the
// rotation-only view and every object's offset from the camera, computed in double.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace sky {

// Textbook LookAt: eye P, target T, world up U; rows r, u, -f with r = normalize(f x U).
glm::dmat4 lookAtMatrix(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& worldUp);
// Textbook OpenGL perspective (gluPerspective): vertical fov in radians, depth to [-1, 1].
glm::mat4 perspectiveMatrix(float fovY, float aspect, float nearPlane, float farPlane);

struct Camera {
  glm::dvec3 position{0.0};     // metres, world
  glm::dvec3 front{1.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  glm::dvec3 right{0.0, 0.0, 1.0};
  glm::dvec3 worldUp{0.0, 1.0, 0.0};
  float fovY = 1.0471976f;      // 60 degrees
  float aspect = 16.0f / 9.0f;
  float nearPlane = 1.0f;       // metres (the original's fix for z-fighting)
  float farPlane = 4000.0f;

  // Points the camera along `direction` with `upHint` (roll follows the hint).
  void lookAlong(const glm::dvec3& direction, const glm::dvec3& upHint);

  glm::dmat4 viewMatrix() const;          // full LookAt, translation included (double)
  glm::mat4 rotationViewMatrix() const;   // LookAt with the eye at the origin (for the GPU)
  glm::mat4 projectionMatrix() const;
  // Offset of a world point from the camera, as the float the GPU gets.
  glm::vec3 relative(const glm::dvec3& world) const { return glm::vec3(world - position); }
};

}  // namespace sky
