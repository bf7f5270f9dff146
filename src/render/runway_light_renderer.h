// Draws the runways' lights (core/terrain/runway_lights.h) as glowing points added to the
// finished view, after the sky: depth-tested against the terrain and the trees, writing no
// depth, their offsets from the camera computed in double. One draw call; nothing by day.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/math/camera.h"
#include "core/terrain/runway_lights.h"
#include "render/gl.h"
#include "render/shader_program.h"

namespace sky {

class RunwayLightRenderer {
 public:
  RunwayLightRenderer() = default;
  ~RunwayLightRenderer();
  RunwayLightRenderer(const RunwayLightRenderer&) = delete;
  RunwayLightRenderer& operator=(const RunwayLightRenderer&) = delete;

  // Deletes every GL object it holds (a lost context); init() starts with it.
  void release();
  bool init(const std::string& shaderDir, std::string& error);
  // `brightness`: 0 by day (nothing drawn) to 1 at night; `seconds`: simulated time (the flash).
  // The number of lights drawn.
  int draw(const std::vector<RunwayLight>& lights, const Camera& camera, int viewportHeight, float brightness, double seconds);

 private:
  struct Vertex {
    float x, y, z;     // metres from the camera
    float r, g, b, a;  // colour; a: the flash's phase
  };
  ShaderProgram program_;
  GLuint vao_ = 0, vbo_ = 0;
  std::size_t capacity_ = 0;  // vertices the buffer holds
  std::vector<Vertex> vertices_;
};

}  // namespace sky
