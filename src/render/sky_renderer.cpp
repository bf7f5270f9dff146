#include "render/sky_renderer.h"

#include <vector>

namespace sky {

namespace {

// The 12 triangles of the cube [-1, 1]^3, counter-clockwise seen from inside (the camera).
std::vector<float> insideOutCube() {
  // Corners counter-clockwise seen from outside the +axis face (u x w = axis); mirroring w
  // makes them so for the -axis face. Each triangle is then listed backwards: seen from inside.
  const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const int order[6] = {0, 2, 1, 0, 3, 2};
  std::vector<float> v;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    for (const float sign : {1.0f, -1.0f}) {
      for (const int k : order) {
        float p[3];
        p[axis] = sign;
        p[u] = corners[k][0];
        p[w] = corners[k][1] * sign;
        v.insert(v.end(), p, p + 3);
      }
    }
  }
  return v;
}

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
  if (!program_.build("sky.vert", "sky.frag", shaderDir, error)) return false;
  const std::vector<float> cube = insideOutCube();
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(cube.size() * sizeof(float)), cube.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);

  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture_);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
#ifdef GL_TEXTURE_CUBE_MAP_SEAMLESS
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // GLES 3 always filters across faces; desktop GL asks
#endif
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  if (cubemap_.size > 0) upload();
  return true;
}

void SkyRenderer::setSky(const SkyState& sky) {
  cubemap_ = bakeSkyCubemap(sky);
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

void SkyRenderer::draw(const Camera& camera) {
  program_.use();
  program_.set("uViewProjection", camera.projectionMatrix() * camera.rotationViewMatrix());
  program_.set("uSky", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture_);
  glDepthFunc(GL_LEQUAL);  // equal to the cleared 1.0: only where nothing was drawn
  glDepthMask(GL_FALSE);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 36);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);  // the frame's default (render/frame.cpp)
}

}  // namespace sky
