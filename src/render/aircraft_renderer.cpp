#include "render/aircraft_renderer.h"

#include <vector>

#include <glm/gtc/matrix_transform.hpp>  // translate
#include <glm/mat3x3.hpp>

#include "core/flight/aircraft_mesh.h"
#include "render/lit_vertex.h"

namespace sky {

AircraftRenderer::~AircraftRenderer() { release(); }

void AircraftRenderer::release() {
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  vao_ = vbo_ = 0;
  program_.release();
  depthProgram_.release();
}

bool AircraftRenderer::init(const std::string& shaderDir, std::string& error) {
  release();
  if (!program_.build("aircraft.vert", "aircraft.frag", {"lit_surface.glsl"}, shaderDir, error)) return false;
  if (!depthProgram_.build("aircraft.vert", "shadow_depth.frag", {}, shaderDir, error)) return false;
  const std::vector<AircraftVertex> mesh = buildAircraftMesh();
  vertexCount_ = static_cast<GLsizei>(mesh.size());
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.size() * sizeof(AircraftVertex)), mesh.data(),
               GL_STATIC_DRAW);
  setLitVertexAttributes<AircraftVertex>();
  glBindVertexArray(0);
  return true;
}

namespace {

glm::mat4 modelMatrix(const Camera& camera, const FlightState& plane) {
  const glm::mat4 t = glm::translate(glm::mat4(1.0f), camera.relative(plane.position));  // double, then float
  const glm::mat4 r = glm::mat4(glm::mat3_cast(glm::quat(plane.orientation)));
  return t * r;  // the mesh is modelled in metres: no scale
}

}  // namespace

void AircraftRenderer::draw(const Camera& camera, const Lighting& light, const FlightState& plane) {
  const glm::mat4 model = modelMatrix(camera, plane);
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(model)));

  program_.use();
  program_.set("uViewProjection", camera.projectionMatrix() * camera.rotationViewMatrix());
  program_.set("uModel", model);
  program_.set("uNormalMatrix", normalMatrix);
  setLightingUniforms(program_, light, camera.farPlane);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, vertexCount_);
  glBindVertexArray(0);
}

void AircraftRenderer::drawDepth(const Camera& camera, const glm::mat4& lightViewProjection, const FlightState& plane) {
  depthProgram_.use();
  depthProgram_.set("uViewProjection", lightViewProjection);
  depthProgram_.set("uModel", modelMatrix(camera, plane));
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, vertexCount_);
  glBindVertexArray(0);
}

}  // namespace sky
