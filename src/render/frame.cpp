#include "render/frame.h"

#include "render/gl.h"

namespace sky {

void beginFrame(const glm::ivec2& fb, const glm::vec3& clearColour) {
  glViewport(0, 0, fb.x, fb.y);
  glClearColor(clearColour.r, clearColour.g, clearColour.b, 1.0f);
  glClearDepthf(1.0f);
  glDepthMask(GL_TRUE);  // the frame's defaults, whatever the last frame's HUD left behind
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

std::string glRendererName() {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(r ? r : "?") + " / " + (v ? v : "?");
}

std::vector<unsigned char> readFrame(const glm::ivec2& fb) {
  std::vector<unsigned char> pixels(static_cast<std::size_t>(fb.x) * fb.y * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, fb.x, fb.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return pixels;
}

}  // namespace sky
