#include "render/runway_light_renderer.h"

#include <cmath>

namespace sky {

RunwayLightRenderer::~RunwayLightRenderer() { release(); }

void RunwayLightRenderer::release() {
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  vao_ = vbo_ = 0;
  capacity_ = 0;
  program_.release();
}

bool RunwayLightRenderer::init(const std::string& shaderDir, std::string& error) {
  release();
  if (!program_.build("runway_lights.vert", "runway_lights.frag", {}, shaderDir, error)) return false;
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, r)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return true;
}

int RunwayLightRenderer::draw(const std::vector<RunwayLight>& lights, const Camera& camera, int viewportHeight,
                              float brightness, double seconds) {
  if (lights.empty() || brightness <= 0.0f || !vao_) return 0;
  vertices_.clear();
  for (const RunwayLight& l : lights) {
    const glm::vec3 at = camera.relative(l.position);  // double, then float
    vertices_.push_back({at.x, at.y, at.z, l.colour.r, l.colour.g, l.colour.b, l.flash});
  }
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const auto bytes = static_cast<GLsizeiptr>(vertices_.size() * sizeof(Vertex));
  if (vertices_.size() > capacity_) {
    glBufferData(GL_ARRAY_BUFFER, bytes, vertices_.data(), GL_DYNAMIC_DRAW);
    capacity_ = vertices_.size();
  } else {
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, vertices_.data());
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  program_.use();
  program_.set("uViewProjection", camera.projectionMatrix() * camera.rotationViewMatrix());
  program_.set("uLogDepth", 2.0f / std::log2(camera.farPlane + 1.0f));
  program_.set("uPixelsPerRadian", static_cast<float>(viewportHeight) / camera.fovY);
  program_.set("uBrightness", brightness);
  program_.set("uTime", static_cast<float>(std::fmod(seconds, 60.0)));  // wrapped in double: a whole number of flashes
#if SKY_GL_NEEDS_PROGRAM_POINT_SIZE_ENABLE
  glEnable(GL_PROGRAM_POINT_SIZE);
#endif
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glDepthMask(GL_FALSE);
  glBindVertexArray(vao_);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(vertices_.size()));
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
#if SKY_GL_NEEDS_PROGRAM_POINT_SIZE_ENABLE
  glDisable(GL_PROGRAM_POINT_SIZE);
#endif
  return static_cast<int>(vertices_.size());
}

}  // namespace sky
