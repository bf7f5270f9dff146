#include "render/sky_renderer.h"

#include <algorithm>
#include <utility>

#include <glm/matrix.hpp>  // inverse

#include "render/texture_sampling.h"

namespace sky {

namespace {

// One triangle covering the whole screen (normalised device coordinates).
constexpr float kScreenTriangle[6] = {-1.0f, -1.0f, 3.0f, -1.0f, -1.0f, 3.0f};

}  // namespace

SkyRenderer::~SkyRenderer() { release(); }

void SkyRenderer::release() {
  if (texture_) glDeleteTextures(1, &texture_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  vao_ = vbo_ = texture_ = 0;
  program_.release();
}

bool SkyRenderer::init(const std::string& shaderDir, std::string& error) {
  release();
  if (!program_.build("sky.vert", "sky.frag", {}, shaderDir, error)) return false;
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, sizeof kScreenTriangle, kScreenTriangle, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);

  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture_);
  sampleLinearClamped(GL_TEXTURE_CUBE_MAP);
#if SKY_GL_NEEDS_SEAMLESS_CUBEMAP_ENABLE
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
#endif
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  if (cubemap_.size > 0) upload();
  return true;
}

void SkyRenderer::setSky(const SkyState& sky) {
  cubemap_ = bakeSkyCubemap(sky);
  if (texture_) upload();
}

void SkyRenderer::setCubemap(SkyCubemap cubemap) {
  cubemap_ = std::move(cubemap);
  if (texture_) upload();
}

void SkyRenderer::upload() {
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int face = 0; face < kCubeFaces; ++face) {
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA8, cubemap_.size, cubemap_.size, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, cubemap_.faces[face].data());
  }
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
}

void SkyRenderer::draw(const Camera& camera, int heightPixels) {
  program_.use();
  program_.set("uInverseViewProjection", glm::inverse(camera.projectionMatrix() * camera.rotationViewMatrix()));
  program_.set("uSky", 0);
  program_.set("uSunDirection", sunDirection_);
  program_.set("uMoonDirection", moon_.direction);
  program_.set("uWorldToStars", worldToStars_);
  program_.set("uStars", starVisibility(sunDirection_));
  program_.set("uPixelAngle", camera.fovY / static_cast<float>(std::max(heightPixels, 1)));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture_);
  glDepthFunc(GL_LEQUAL);  // equal to the cleared 1.0: only where nothing was drawn
  glDepthMask(GL_FALSE);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);  // the frame's default (render/frame.cpp)
}

}  // namespace sky
