#include "render/terrain_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/terrain/terrain_colour.h"

namespace sky {

namespace {

constexpr GLuint kTileUnit = 1;  // texture unit of the tile pages (0 is the sky, 2 and 3 the air: lighting.h)
constexpr int kMaxLayersPerPage = 512;

double positiveModulo(double v, double period) {
  const double m = std::fmod(v, period);
  return m < 0.0 ? m + period : m;
}

}  // namespace

TerrainRenderer::~TerrainRenderer() { release(); }

void TerrainRenderer::release() {
  clear();
  pages_.clear();
  if (instanceBuffer_) glDeleteBuffers(1, &instanceBuffer_);
  if (gridBuffer_) glDeleteBuffers(1, &gridBuffer_);
  if (indexBuffer_) glDeleteBuffers(1, &indexBuffer_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  vao_ = gridBuffer_ = indexBuffer_ = instanceBuffer_ = 0;
  instanceCapacity_ = 0;
  program_.release();
  depthProgram_.release();
}

bool TerrainRenderer::init(const TerrainParams& params, const std::string& shaderDir, std::string& error) {
  release();
  params_ = params;
  wavePeriod_ = 4096.0;  // the noise's period (shaders/surface_noise.glsl): too long to be seen repeating
  if (!program_.build("terrain.vert", "terrain.frag", {"lit_surface.glsl", "surface_noise.glsl"}, shaderDir, error)) return false;
  if (!depthProgram_.build("terrain.vert", "shadow_depth.frag", {}, shaderDir, error)) return false;
  GLint maxLayers = 0;
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
  layersPerPage_ = std::clamp(static_cast<int>(maxLayers), 1, kMaxLayersPerPage);

  // The one grid every patch is drawn from: vertex (column, row), and its triangles.
  const int cells = params.cellsPerTile, n = cells + 1;
  std::vector<float> grid;
  grid.reserve(static_cast<std::size_t>(n) * n * 2);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) grid.insert(grid.end(), {static_cast<float>(c), static_cast<float>(r)});
  }
  const std::vector<std::uint16_t> indices = buildTileIndices(cells);
  indexCount_ = static_cast<GLsizei>(indices.size());

  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &gridBuffer_);
  glBindBuffer(GL_ARRAY_BUFFER, gridBuffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(grid.size() * sizeof(float)), grid.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glGenBuffers(1, &indexBuffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);  // recorded in the vertex array
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint16_t)),
               indices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &instanceBuffer_);
  glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer_);
  for (GLuint a = 1; a <= 2; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribDivisor(a, 1);
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return true;
}

TerrainRenderer::Slot TerrainRenderer::allocate() {
  auto page = std::find_if(pages_.begin(), pages_.end(), [](const Page& p) { return !p.freeLayers.empty(); });
  if (page == pages_.end()) {
    Page fresh;
    const int n = params_.cellsPerTile + 1;
    glGenTextures(1, &fresh.texture);
    glBindTexture(GL_TEXTURE_2D_ARRAY, fresh.texture);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // integer texels: fetched, never filtered
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32UI, n, n, layersPerPage_, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
    for (int layer = layersPerPage_ - 1; layer >= 0; --layer) fresh.freeLayers.push_back(layer);
    // Reuse the first page a cleared texture left, so page numbers stay small.
    page = std::find_if(pages_.begin(), pages_.end(), [](const Page& p) { return p.texture == 0; });
    if (page == pages_.end()) page = pages_.insert(pages_.end(), std::move(fresh));
    else *page = std::move(fresh);
  }
  Slot slot;
  slot.page = static_cast<int>(page - pages_.begin());
  slot.layer = page->freeLayers.back();
  page->freeLayers.pop_back();
  return slot;
}

void TerrainRenderer::upload(const TileMesh& mesh) {
  remove(mesh.key);
  Slot slot = allocate();
  slot.origin = mesh.origin;
  slot.level = mesh.key.level;
  packTileTexels(mesh, texels_);
  const int n = params_.cellsPerTile + 1;
  glBindTexture(GL_TEXTURE_2D_ARRAY, pages_[static_cast<std::size_t>(slot.page)].texture);
  glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, slot.layer, n, n, 1, GL_RGBA_INTEGER, GL_UNSIGNED_INT, texels_.data());
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  tiles_.emplace(mesh.key, slot);
}

void TerrainRenderer::remove(const TileKey& key) {
  const auto it = tiles_.find(key);
  if (it == tiles_.end()) return;
  Page& page = pages_[static_cast<std::size_t>(it->second.page)];
  page.freeLayers.push_back(it->second.layer);
  tiles_.erase(it);
  if (static_cast<int>(page.freeLayers.size()) == layersPerPage_) {  // empty: give its memory back
    glDeleteTextures(1, &page.texture);
    page = Page{};
  }
}

void TerrainRenderer::clear() {
  for (Page& page : pages_) {
    if (page.texture) glDeleteTextures(1, &page.texture);
    page = Page{};
  }
  tiles_.clear();
}

void TerrainRenderer::apply(TerrainChanges& changes) {
  if (changes.dropAll) clear();
  for (const TileKey& key : changes.evictions) remove(key);
  for (const auto& mesh : changes.uploads) {
    if (mesh->key.level != kForestLevel) upload(*mesh);  // a forest alone: the trees' (tree_renderer.h)
  }
}

double TerrainRenderer::bytesHeld() const {
  const double n = params_.cellsPerTile + 1.0;
  const double pages = static_cast<double>(std::count_if(pages_.begin(), pages_.end(), [](const Page& p) { return p.texture != 0; }));
  return pages * n * n * layersPerPage_ * sizeof(TileTexel) + n * n * 2 * sizeof(float) +
         static_cast<double>(indexCount_) * sizeof(std::uint16_t) + static_cast<double>(instanceCapacity_) * sizeof(Instance);
}

DrawStats TerrainRenderer::collect(const TerrainDrawList& list, const Camera& camera) {
  DrawStats stats;
  // Group the patches it holds by page, each page's instances one run in the buffer.
  byPage_.resize(pages_.size());
  for (auto& instances : byPage_) instances.clear();
  for (const DrawPatch& patch : list.patches) {
    const auto it = tiles_.find(patch.key);
    if (it == tiles_.end()) continue;
    const Slot& s = it->second;
    const glm::vec3 offset = camera.relative(s.origin);  // double subtraction, then float
    byPage_[static_cast<std::size_t>(s.page)].push_back(
        {offset.x, offset.z, static_cast<float>(params_.cellSize * std::ldexp(1.0, s.level)), static_cast<float>(s.layer),
         patch.morphStart, patch.morphEnd, static_cast<float>(positiveModulo(s.origin.x, wavePeriod_)),
         static_cast<float>(positiveModulo(s.origin.z, wavePeriod_))});
    ++stats.patchesPerLevel[std::min(std::max(patch.key.level, 0), DrawStats::kLevels - 1)];
  }
  std::size_t total = 0;
  for (const auto& instances : byPage_) total += instances.size();
  glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer_);
  if (total > instanceCapacity_) {
    instanceCapacity_ = std::max(total, instanceCapacity_ * 2);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instanceCapacity_ * sizeof(Instance)), nullptr, GL_DYNAMIC_DRAW);
  }
  std::size_t first = 0;
  for (const auto& instances : byPage_) {
    if (instances.empty()) continue;
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * sizeof(Instance)),
                    static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)), instances.data());
    first += instances.size();
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return stats;
}

void TerrainRenderer::drawPages(const ShaderProgram& program, DrawStats& stats) {
  program.set("uTiles", static_cast<int>(kTileUnit));
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer_);
  glActiveTexture(GL_TEXTURE0 + kTileUnit);
  std::size_t first = 0;
  for (std::size_t page = 0; page < byPage_.size(); ++page) {
    const auto& instances = byPage_[page];
    if (instances.empty()) continue;
    // GLES 3 has no base instance: the run's offset goes into the attribute pointers.
    const auto at = [&](std::size_t member) { return reinterpret_cast<void*>(first * sizeof(Instance) + member); };
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Instance), at(offsetof(Instance, offsetX)));
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Instance), at(offsetof(Instance, morphStart)));
    glBindTexture(GL_TEXTURE_2D_ARRAY, pages_[page].texture);
    glDrawElementsInstanced(GL_TRIANGLES, indexCount_, GL_UNSIGNED_SHORT, nullptr, static_cast<GLsizei>(instances.size()));
    ++stats.drawCalls;
    stats.triangles += static_cast<long long>(indexCount_ / 3) * static_cast<long long>(instances.size());
    first += instances.size();
  }
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void TerrainRenderer::setRunways(const std::vector<Airfield>* airfields, const Camera& camera) {
  // The nearest first; their centres from the camera in double, then as floats (no jitter far out).
  std::vector<const Airfield*> nearest;
  if (airfields) {
    for (const Airfield& f : *airfields) nearest.push_back(&f);
  }
  const glm::dvec2 eye(camera.position.x, camera.position.z);
  const auto distance = [&](const Airfield* f) { return glm::length(f->centre - eye); };
  std::sort(nearest.begin(), nearest.end(), [&](const Airfield* a, const Airfield* b) { return distance(a) < distance(b); });
  const int count = std::min(static_cast<int>(nearest.size()), kRunways);
  program_.set("uRunways", count);
  for (int i = 0; i < count; ++i) {
    const Airfield& f = *nearest[static_cast<std::size_t>(i)];
    const std::string at = "[" + std::to_string(i) + "]";
    const glm::dvec2 centre = f.centre - eye;
    program_.set(("uRunway" + at).c_str(), glm::vec4(centre.x, centre.y, f.along.x, f.along.y));
    program_.set(("uRunwaySize" + at).c_str(), glm::vec2(f.length / 2, f.width / 2));
  }
}

DrawStats TerrainRenderer::draw(const TerrainDrawList& list, const Camera& camera, const Lighting& light,
                                double seconds, const TerrainStyle& style) {
  DrawStats stats = collect(list, camera);
  program_.use();
  program_.set("uViewProjection", camera.projectionMatrix() * camera.rotationViewMatrix());
  setLightingUniforms(program_, light, camera.farPlane);
  program_.set("uTime", static_cast<float>(std::fmod(seconds, 60.0)));  // wrapped in double
  program_.set("uWavePeriod", static_cast<float>(wavePeriod_));
  program_.set("uShallowWater", colours::kShallowWater);
  program_.set("uDeepWater", colours::kDeepWater);
  program_.set("uSand", colours::kSand);
  program_.set("uWetSand", continentsColours::kWetSand);
  const bool continents = style.preset == TerrainPreset::Continents;
  program_.set("uContinents", continents ? 1 : 0);
  program_.set("uDetail", continents && style.detail ? 1 : 0);  // classic keeps the original design's look
  program_.set("uEyeHeight", list.eyeHeight);
  program_.set("uCameraY", static_cast<float>(camera.position.y));  // tiles' origins lie at y = 0
  setRunways(style.airfields, camera);
#if SKY_GL_HAS_POLYGON_MODE
  if (style.wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
#else
  (void)style.wireframe;
#endif
  drawPages(program_, stats);
#if SKY_GL_HAS_POLYGON_MODE
  if (style.wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
#endif
  stats.terrainBytes = bytesHeld();
  return stats;
}

int TerrainRenderer::drawDepth(const TerrainDrawList& casters, const Camera& camera, const glm::mat4& lightViewProjection) {
  DrawStats stats = collect(casters, camera);
  depthProgram_.use();
  depthProgram_.set("uViewProjection", lightViewProjection);
  depthProgram_.set("uEyeHeight", casters.eyeHeight);  // the camera's morph: the same surface it sees
  depthProgram_.set("uCameraY", static_cast<float>(camera.position.y));
  drawPages(depthProgram_, stats);
  return stats.drawCalls;
}

}  // namespace sky
