#include "render/terrain_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/terrain/terrain_colour.h"
#include "render/lit_vertex.h"

namespace sky {

TerrainRenderer::~TerrainRenderer() { release(); }

void TerrainRenderer::release() {
  clear();
  if (indexBuffer_) glDeleteBuffers(1, &indexBuffer_);
  indexBuffer_ = 0;
  program_.release();
}

bool TerrainRenderer::init(const TerrainParams& params, const std::string& shaderDir, std::string& error) {
  release();
  const int cellsPerTile = params.cellsPerTile;
  wavePeriod_ = tileSize(params, 0);
  if (!program_.build("terrain.vert", "terrain.frag", "lit_surface.glsl", shaderDir, error)) return false;
  const std::vector<std::uint16_t> indices = buildTileIndices(cellsPerTile);
  indexCount_ = static_cast<GLsizei>(indices.size());
  glGenBuffers(1, &indexBuffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint16_t)),
               indices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  return true;
}

void TerrainRenderer::upload(const TileMesh& mesh) {
  remove(mesh.key);
  GpuTile t;
  t.origin = mesh.origin;
  glGenVertexArrays(1, &t.vao);
  glGenBuffers(1, &t.vbo);
  glBindVertexArray(t.vao);
  glBindBuffer(GL_ARRAY_BUFFER, t.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(TerrainVertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  setLitVertexAttributes<TerrainVertex>();
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, sizeof(TerrainVertex),
                        reinterpret_cast<void*>(offsetof(TerrainVertex, coarseHeight)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);  // recorded in the VAO
  glBindVertexArray(0);
  tiles_.emplace(mesh.key, t);
}

void TerrainRenderer::releaseTile(GpuTile& t) {
  glDeleteBuffers(1, &t.vbo);
  glDeleteVertexArrays(1, &t.vao);
}

void TerrainRenderer::remove(const TileKey& key) {
  const auto it = tiles_.find(key);
  if (it == tiles_.end()) return;
  releaseTile(it->second);
  tiles_.erase(it);
}

void TerrainRenderer::clear() {
  for (auto& [key, t] : tiles_) releaseTile(t);
  tiles_.clear();
}

void TerrainRenderer::apply(TerrainChanges& changes) {
  if (changes.dropAll) clear();
  for (const TileKey& key : changes.evictions) remove(key);
  for (const auto& mesh : changes.uploads) upload(*mesh);
}

DrawStats TerrainRenderer::draw(const TerrainDrawList& list, const Camera& camera, const Lighting& light,
                                double seconds, bool wireframe) {
  DrawStats stats;
  const glm::mat4 viewProjection = camera.projectionMatrix() * camera.rotationViewMatrix();
  program_.use();
  program_.set("uViewProjection", viewProjection);
  setLightingUniforms(program_, light, camera.farPlane);
  program_.set("uTime", static_cast<float>(std::fmod(seconds, 60.0)));  // wrapped in double
  program_.set("uWavePeriod", static_cast<float>(wavePeriod_));
  program_.set("uShallowWater", colours::kShallowWater);
  program_.set("uDeepWater", colours::kDeepWater);
#if SKY_GL_HAS_POLYGON_MODE
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
#else
  (void)wireframe;
#endif
  program_.set("uEyeHeight", list.eyeHeight);
  const GLint offsetLocation = program_.uniform("uTileOffset");
  const GLint morphLocation = program_.uniform("uMorph");
  for (const DrawPatch& patch : list.patches) {
    const auto it = tiles_.find(patch.key);
    if (it == tiles_.end()) continue;
    const GpuTile& t = it->second;
    const glm::vec3 offset = camera.relative(t.origin);  // double subtraction, then float
    glUniform3f(offsetLocation, offset.x, offset.y, offset.z);
    glUniform2f(morphLocation, patch.morphStart, patch.morphEnd);
    glBindVertexArray(t.vao);
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_SHORT, nullptr);
    ++stats.drawCalls;
    stats.triangles += indexCount_ / 3;
    ++stats.patchesPerLevel[std::min(std::max(patch.key.level, 0), DrawStats::kLevels - 1)];
  }
  glBindVertexArray(0);
#if SKY_GL_HAS_POLYGON_MODE
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
#endif
  return stats;
}

}  // namespace sky
