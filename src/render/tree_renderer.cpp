#include "render/tree_renderer.h"

#include <algorithm>
#include <cmath>

#include "render/lit_vertex.h"

namespace sky {

TreeRenderer::~TreeRenderer() { release(); }

void TreeRenderer::release() {
  for (int k = 0; k < kTreeKinds; ++k) releaseMesh(mesh_[k]), releaseMesh(shadowShape_[k]);
  releaseMesh(card_);
  for (GLuint* b : {&viewInstances_, &shadowInstances_}) {
    if (*b) glDeleteBuffers(1, b);
    *b = 0;
  }
  viewCapacity_ = shadowCapacity_ = 0;
  program_.release();
  cardProgram_.release();
  depthProgram_.release();
  ready_ = false;
}

namespace {

// The cards' thinning keeps at least this share of the trees, drawn 1 / sqrt(share) wider.
constexpr float kThinnest = 0.25f;

// Whether the tree standing at `foot`, as wide as its widest card, may show in `seen`.
bool mayShow(const Frustum& seen, const Tree& t, const glm::vec3& foot) {
  const float r = t.radius / std::sqrt(kThinnest);
  return seen.intersects(foot - glm::vec3(r, 0.0f, r), foot + glm::vec3(r, t.height, r));
}

}  // namespace

std::size_t TreeRenderer::Mesh::bytes() const {
  return static_cast<std::size_t>(vertices) * sizeof(TreeVertex) + static_cast<std::size_t>(indices) * sizeof(std::uint16_t);
}

// A vertex array of the triangles, each vertex once (locations 0 - 2) and three indices a
// triangle, with the per-tree attributes (3, 4) stepping per instance.
TreeRenderer::Mesh TreeRenderer::makeMesh(const std::vector<TreeVertex>& triangles) {
  Mesh mesh;
  const IndexedTreeMesh shape = indexTreeMesh(triangles);
  const std::vector<TreeVertex>& vertices = shape.vertices;
  glGenVertexArrays(1, &mesh.vao);
  glBindVertexArray(mesh.vao);
  glGenBuffers(1, &mesh.vertexBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vertexBuffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(TreeVertex)), vertices.data(), GL_STATIC_DRAW);
  mesh.vertices = static_cast<GLsizei>(vertices.size());
  glGenBuffers(1, &mesh.indexBuffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indexBuffer);  // kept by the vertex array
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(shape.indices.size() * sizeof(std::uint16_t)),
               shape.indices.data(), GL_STATIC_DRAW);
  mesh.indices = static_cast<GLsizei>(shape.indices.size());
  setLitVertexAttributes<TreeVertex>();
  for (GLuint a = 3; a <= 4; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribDivisor(a, 1);
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  return mesh;
}

void TreeRenderer::releaseMesh(Mesh& mesh) {
  for (GLuint* b : {&mesh.vertexBuffer, &mesh.indexBuffer}) {
    if (*b) glDeleteBuffers(1, b);
  }
  if (mesh.vao) glDeleteVertexArrays(1, &mesh.vao);
  mesh = Mesh{};
}

bool TreeRenderer::init(const TerrainParams& params, const std::string& shaderDir, std::string& error) {
  release();
  params_ = params;
  // The trees are lit per vertex, so lit_surface.glsl goes to both stages.
  const std::vector<std::string> lit = {"lit_surface.glsl"};
  if (!program_.build("tree.vert", "tree.frag", lit, shaderDir, error, lit)) return false;
  if (!cardProgram_.build("tree_card.vert", "tree_card.frag", lit, shaderDir, error, lit)) return false;
  if (!depthProgram_.build("tree.vert", "shadow_depth.frag", {}, shaderDir, error, {"tree_depth.glsl"})) return false;
  for (int k = 0; k < kTreeKinds; ++k) {
    mesh_[k] = makeMesh(buildTreeMesh(static_cast<TreeKind>(k)));
    shadowShape_[k] = makeMesh(buildTreeShadowMesh(static_cast<TreeKind>(k)));
  }
  card_ = makeMesh(buildTreeCard());
  glGenBuffers(1, &viewInstances_);
  glGenBuffers(1, &shadowInstances_);
  ready_ = true;
  return true;
}

void TreeRenderer::apply(const TerrainChanges& changes) {
  if (changes.dropAll) {
    tiles_.clear();
    forests_.clear();
    treesHeld_ = 0;
  }
  for (const TileKey& key : changes.evictions) {
    if (key.level == kForestLevel) {
      const auto f = forests_.find({0, key.x, key.z});
      if (f == forests_.end()) continue;
      treesHeld_ -= f->second.trees.size();
      forests_.erase(f);
      continue;
    }
    const auto it = tiles_.find(key);
    if (it == tiles_.end()) continue;
    treesHeld_ -= it->second.size();
    tiles_.erase(it);
  }
  for (const auto& mesh : changes.uploads) {
    if (mesh->key.level == kForestLevel) {
      Forest& f = forests_[{0, mesh->key.x, mesh->key.z}];
      treesHeld_ -= f.trees.size();
      f.trees = mesh->trees;
      f.origin = mesh->origin;
      f.minHeight = mesh->minHeight;
      f.maxHeight = mesh->maxHeight;
      treesHeld_ += f.trees.size();
      continue;
    }
    if (mesh->trees.empty()) continue;
    std::vector<Tree>& held = tiles_[mesh->key];
    treesHeld_ -= held.size();
    held = mesh->trees;
    treesHeld_ += held.size();
  }
}

void TreeRenderer::add(const Tree& t, const glm::vec3& foot, float d, float meshFrom, float meshTo, float cardFrom,
                       float cardTo, std::vector<Instance> (&mesh)[kTreeKinds], std::vector<Instance>* cards) const {
  const float kind = static_cast<float>(t.kind), tint = static_cast<float>(t.tint) / 255.0f;
  if (d >= meshFrom && d < meshTo) mesh[static_cast<int>(t.kind)].push_back({foot.x, foot.y, foot.z, t.height, t.radius, t.yaw, tint, kind + 0.5f});
  if (!cards || d < cardFrom || d >= cardTo) return;
  // Thinning: from thinFrom the cards keep a share of the trees falling to kThinnest at the bands'
  // end, each tree fading out at its own distance (its yaw is its draw) while the rest widen to
  // keep the canopy's cover.
  constexpr float kFadeShare = 0.08f;
  const float span = std::max(bands_.cardEnd - bands_.thinFrom, 1.0f);
  const float share = 1.0f - (1.0f - kThinnest) * std::clamp((d - bands_.thinFrom) / span, 0.0f, 1.0f);
  const float draw = t.yaw * (1.0f / 6.28318530718f);
  const float alpha = std::clamp((share * (1.0f + kFadeShare) - draw) / kFadeShare, 0.0f, 1.0f);  // all whole at share 1
  if (alpha <= 0.0f) return;
  cards->push_back({foot.x, foot.y, foot.z, t.height, t.radius / std::sqrt(share), t.yaw, tint, kind + 0.5f * alpha});
}

void TreeRenderer::gather(const TerrainDrawList& list, const Camera& camera, const Frustum& seen, float meshFrom,
                          float meshTo, float cardFrom, float cardTo, std::vector<Instance> (&mesh)[kTreeKinds],
                          std::vector<Instance>* cards) const {
  const float eye2 = list.eyeHeight * list.eyeHeight;
  const float reach = std::max(meshTo, cardTo);
  for (const DrawPatch& patch : list.patches) {
    if (patch.key.level != 0) continue;
    const auto it = tiles_.find(patch.key);
    if (it == tiles_.end()) continue;
    const glm::dvec3 origin = tileOrigin(params_, patch.key) - camera.position;  // double, then float
    const float ox = static_cast<float>(origin.x), oz = static_cast<float>(origin.z), oy = static_cast<float>(origin.y);
    const float morphSpan = std::max(patch.morphEnd - patch.morphStart, 1e-3f);
    for (const Tree& t : it->second) {
      const float x = ox + t.x, z = oz + t.z;
      const float across2 = x * x + z * z;
      const float d = std::sqrt(across2 + eye2);  // the terrain's morph distance (terrain.vert)
      if (d >= reach) continue;
      const float k = std::clamp((d - patch.morphStart) / morphSpan, 0.0f, 1.0f);
      const glm::vec3 foot(x, oy + t.base + (t.coarseBase - t.base) * k, z);
      if (!mayShow(seen, t, foot)) continue;
      add(t, foot, d, meshFrom, meshTo, cardFrom, cardTo, mesh, cards);
    }
  }
}

void TreeRenderer::gatherForests(const TerrainDrawList& view, const Camera& camera, const TreeBands& bands) {
  // The forests' tiles where no finest patch is drawn: the same trees, on the finest level's ground.
  drawnFinest_.clear();
  for (const DrawPatch& p : view.patches) {
    if (p.key.level == 0) drawnFinest_.insert(p.key);
  }
  const Frustum frustum(camera.projectionMatrix() * camera.rotationViewMatrix());
  const float eye2 = view.eyeHeight * view.eyeHeight;
  const float size = static_cast<float>(tileSize(params_, 0));
  for (const auto& [key, f] : forests_) {
    if (f.trees.empty() || drawnFinest_.count(key)) continue;
    const glm::dvec3 origin = f.origin - camera.position;  // double, then float
    const glm::vec3 at(origin);
    if (!frustum.intersects(at + glm::vec3(0.0f, f.minHeight, 0.0f), at + glm::vec3(size, f.maxHeight, size))) continue;
    const float nx = std::max({at.x, 0.0f, -(at.x + size)}), nz = std::max({at.z, 0.0f, -(at.z + size)});
    if (std::sqrt(nx * nx + nz * nz + eye2) >= bands.cardEnd) continue;
    for (const Tree& t : f.trees) {
      const float x = at.x + t.x, z = at.z + t.z;
      const float d = std::sqrt(x * x + z * z + eye2);
      if (d >= bands.cardEnd) continue;
      const glm::vec3 foot(x, at.y + t.base, z);
      if (!mayShow(frustum, t, foot)) continue;
      add(t, foot, d, 0.0f, bands.meshEnd, bands.meshFade, bands.cardEnd, viewMesh_, &cards_);
    }
  }
}

void TreeRenderer::prepare(const TerrainDrawList& view, const std::vector<TerrainDrawList>* casters,
                           const std::vector<glm::mat4>& lights, const Camera& camera, const TreeBands& bands) {
  bands_ = bands;
  stats_ = TreeDrawStats{};
  for (int k = 0; k < kTreeKinds; ++k) {
    viewMesh_[k].clear();
    for (auto& cascade : shadowMesh_) cascade[k].clear();
  }
  cards_.clear();
  if (!ready_) return;
  gather(view, camera, Frustum(camera.projectionMatrix() * camera.rotationViewMatrix()), 0.0f, bands.meshEnd,
         bands.meshFade, bands.cardEnd, viewMesh_, &cards_);
  gatherForests(view, camera, bands);
  // Each of the first cascades' casters: the trees on the patches its light sees, in its box.
  shadowCascades_ = 0;
  if (casters) {
    shadowCascades_ = std::min({bands.shadowCascades, static_cast<int>(casters->size()), static_cast<int>(lights.size()),
                                kMaxShadowCascades});
  }
  for (int i = 0; i < shadowCascades_; ++i) {
    gather((*casters)[static_cast<std::size_t>(i)], camera, Frustum(lights[static_cast<std::size_t>(i)]), 0.0f,
           bands.meshEnd, 0.0f, 0.0f, shadowMesh_[i], nullptr);
  }
  // The view's instances: the conifers, the broadleaves, then the cards; the shadows' cascade by
  // cascade likewise.
  const std::vector<Instance>* seen[3] = {&viewMesh_[0], &viewMesh_[1], &cards_};
  upload(viewInstances_, viewCapacity_, seen, 3);
  std::vector<const std::vector<Instance>*> shadow;
  for (int i = 0; i < shadowCascades_; ++i) {
    for (int k = 0; k < kTreeKinds; ++k) shadow.push_back(&shadowMesh_[i][k]);
  }
  upload(shadowInstances_, shadowCapacity_, shadow.data(), static_cast<int>(shadow.size()));
  stats_.meshInstances = static_cast<int>(viewMesh_[0].size() + viewMesh_[1].size());
  stats_.cardInstances = static_cast<int>(cards_.size());
  std::size_t shapes = card_.bytes();
  for (int k = 0; k < kTreeKinds; ++k) shapes += mesh_[k].bytes() + shadowShape_[k].bytes();
  stats_.bytes = static_cast<double>(treesHeld_ * sizeof(Tree) + viewCapacity_ + shadowCapacity_ + shapes);
}

void TreeRenderer::upload(GLuint buffer, std::size_t& capacity, const std::vector<Instance>* const* lists, int count) {
  staging_.clear();
  for (int i = 0; i < count; ++i) staging_.insert(staging_.end(), lists[i]->begin(), lists[i]->end());
  if (staging_.empty()) return;
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const std::size_t bytes = staging_.size() * sizeof(Instance);
  if (bytes > capacity) {
    capacity = bytes * 3 / 2;  // room to grow, so the store is seldom made again
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), staging_.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void TreeRenderer::drawInstances(const Mesh& mesh, GLuint buffer, std::size_t first, std::size_t count) {
  glBindVertexArray(mesh.vao);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const GLsizei stride = sizeof(Instance);
  const std::size_t at = first * sizeof(Instance);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(at));
  glVertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(at + 4 * sizeof(float)));
  glDrawElementsInstanced(GL_TRIANGLES, mesh.indices, GL_UNSIGNED_SHORT, nullptr, static_cast<GLsizei>(count));
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindVertexArray(0);
}

int TreeRenderer::drawDepth(int cascade, const glm::mat4& lightViewProjection) {
  if (!ready_ || cascade >= shadowCascades_) return 0;
  depthProgram_.use();
  depthProgram_.set("uViewProjection", lightViewProjection);
  int calls = 0;
  std::size_t first = 0;
  for (int i = 0; i < cascade; ++i) {
    for (int k = 0; k < kTreeKinds; ++k) first += shadowMesh_[i][k].size();
  }
  for (int k = 0; k < kTreeKinds; ++k) {
    const std::vector<Instance>& trees = shadowMesh_[cascade][k];
    if (!trees.empty()) {
      drawInstances(shadowShape_[k], shadowInstances_, first, trees.size());
      ++calls;
    }
    first += trees.size();
  }
  stats_.shadowDrawCalls += calls;
  return calls;
}

void TreeRenderer::draw(const Camera& camera, const Lighting& light) {
  if (!ready_) return;
  const glm::mat4 viewProjection = camera.projectionMatrix() * camera.rotationViewMatrix();
  program_.use();
  program_.set("uViewProjection", viewProjection);
  setLightingUniforms(program_, light, camera.farPlane);
  program_.set("uMeshFade", glm::vec2(bands_.meshFade, bands_.meshEnd));
  std::size_t first = 0;
  for (int k = 0; k < kTreeKinds; ++k) {
    if (!viewMesh_[k].empty()) {
      drawInstances(mesh_[k], viewInstances_, first, viewMesh_[k].size());
      ++stats_.drawCalls;
      stats_.triangles += static_cast<long long>(mesh_[k].triangles()) * static_cast<long long>(viewMesh_[k].size());
    }
    first += viewMesh_[k].size();
  }
  if (!cards_.empty()) {
    cardProgram_.use();
    cardProgram_.set("uViewProjection", viewProjection);
    setLightingUniforms(cardProgram_, light, camera.farPlane);
    cardProgram_.set("uMeshFade", glm::vec4(bands_.meshFade, bands_.meshEnd, bands_.cardFade, bands_.cardEnd));
    glDisable(GL_CULL_FACE);  // turned to the eye either way round
    drawInstances(card_, viewInstances_, first, cards_.size());
    glEnable(GL_CULL_FACE);
    ++stats_.drawCalls;
    stats_.triangles += static_cast<long long>(card_.triangles()) * static_cast<long long>(cards_.size());
  }
}

}  // namespace sky
