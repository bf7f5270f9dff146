// Draws the player's plane (core/aircraft_mesh.h) lit and fogged like the terrain, relative to
// the camera: model = T * R, T the plane's offset from the camera computed in double.
#pragma once

#include <string>

#include "core/math/camera.h"
#include "core/flight/flight_model.h"
#include "render/gl.h"
#include "render/lighting.h"
#include "render/shader_program.h"

namespace sky {

class AircraftRenderer {
 public:
  AircraftRenderer() = default;
  ~AircraftRenderer();
  AircraftRenderer(const AircraftRenderer&) = delete;
  AircraftRenderer& operator=(const AircraftRenderer&) = delete;

  // Deletes every GL object it holds; run when the context is lost (the calls are then
  // ignored), so a restored context starts from nothing. init() starts with it.
  void release();
  // Builds the mesh and its GL objects (again after a lost context).
  bool init(const std::string& shaderDir, std::string& error);
  // `plane` is the state to show (interpolated between fixed steps).
  void draw(const Camera& camera, const Lighting& light, const FlightState& plane);
  // Its depth as the sun sees it (the shadow pass, render/shadow_maps.h).
  void drawDepth(const Camera& camera, const glm::mat4& lightViewProjection, const FlightState& plane);
  int triangleCount() const { return vertexCount_ / 3; }

 private:
  ShaderProgram program_;
  ShaderProgram depthProgram_;  // aircraft.vert with shadow_depth.frag
  GLuint vao_ = 0, vbo_ = 0;
  GLsizei vertexCount_ = 0;
};

}  // namespace sky
