// Draws the forests (core/terrain/forest.h): the trees the finest tiles carry and, beyond the finest
// patches, the same trees from the forests' own tiles (terrain.h's kForestLevel), kept per tile as
// the terrain pipeline uploads and evicts them. Each frame the trees in the view's frustum are
// parted by distance into the near trees (3D meshes, one instanced draw per kind) and the far ones
// (cards facing the eye, whose outline the fragment shader cuts, both kinds in one draw); over a
// band where the two meet each fades into the other by a screen-space dither, and the cards fade
// out the same way at the bands' end, so no ring pops. Both are lit per vertex (tree.vert,
// tree_card.vert). The near trees of each of the first shadow cascades' casters in its light's box
// go into it as coarse trees of the same outline (one draw per kind each).
// The instances carry the tree's foot relative to the camera, computed in double, and on the
// surface the terrain draws there: the foot morphs with its patch towards the coarser level.
#pragma once

#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/math/camera.h"
#include "core/math/frustum.h"
#include "core/terrain/forest.h"
#include "core/terrain/terrain_changes.h"
#include "core/terrain/tree_mesh.h"
#include "render/gl.h"
#include "render/lighting.h"
#include "render/shader_program.h"

namespace sky {

struct TreeDrawStats {
  int meshInstances = 0, cardInstances = 0;  // drawn this frame, in the view
  int drawCalls = 0, shadowDrawCalls = 0;
  long long triangles = 0;  // the view's
  double bytes = 0.0;       // CPU copies of the tiles' trees, the GPU's meshes and instances
};

class TreeRenderer {
 public:
  TreeRenderer() = default;
  ~TreeRenderer();
  TreeRenderer(const TreeRenderer&) = delete;
  TreeRenderer& operator=(const TreeRenderer&) = delete;

  void release();
  bool init(const TerrainParams& params, const std::string& shaderDir, std::string& error);
  // The trees of the tiles the pipeline uploads and evicts this frame (before the terrain
  // renderer takes the uploads).
  void apply(const TerrainChanges& changes);
  // This frame's instances: the view's from `view`, each tree in the view's frustum; each of the
  // first cascades' from its casters, each tree in its light's box (`lights`: the cascades'
  // transforms, camera-relative, as `casters`).
  void prepare(const TerrainDrawList& view, const std::vector<TerrainDrawList>* casters, const std::vector<glm::mat4>& lights,
               const Camera& camera, const TreeBands& bands);
  // The near trees' depth into one cascade (after prepare). Returns the draw calls.
  int drawDepth(int cascade, const glm::mat4& lightViewProjection);
  void draw(const Camera& camera, const Lighting& light);
  const TreeDrawStats& stats() const { return stats_; }

 private:
  // Per tree, per draw (shaders/tree.vert): aTree, aShape.
  struct Instance {
    float x, y, z, height;  // foot minus camera (metres); metres
    float radius, yaw, tint;
    float kindAndAlpha;     // the kind (0 conifer, 1 broadleaf) + half its opacity (the cards' thinning)
  };
  // One tree into the meshes and the cards whose bands `d` is in.
  void add(const Tree& t, const glm::vec3& foot, float d, float meshFrom, float meshTo, float cardFrom, float cardTo,
           std::vector<Instance> (&mesh)[kTreeKinds], std::vector<Instance>* cards) const;
  // The trees of the list's finest patches in the bands, those whose bounds meet `seen`.
  void gather(const TerrainDrawList& list, const Camera& camera, const Frustum& seen, float meshFrom, float meshTo,
              float cardFrom, float cardTo, std::vector<Instance> (&mesh)[kTreeKinds], std::vector<Instance>* cards) const;
  // The lists one after the other into `buffer` (grown as needed).
  // The far trees: the forests' tiles (terrain.h's kForestLevel) in view where no finest patch is.
  void gatherForests(const TerrainDrawList& view, const Camera& camera, const TreeBands& bands);
  void upload(GLuint buffer, std::size_t& capacity, const std::vector<Instance>* const* lists, int count);
  // A tree's shape on the GPU: its vertices, and three indices a triangle.
  struct Mesh {
    GLuint vao = 0, vertexBuffer = 0, indexBuffer = 0;
    GLsizei vertices = 0, indices = 0;
    GLsizei triangles() const { return indices / 3; }
    std::size_t bytes() const;
  };
  static Mesh makeMesh(const std::vector<TreeVertex>& triangles);
  static void releaseMesh(Mesh& mesh);
  void drawInstances(const Mesh& mesh, GLuint buffer, std::size_t first, std::size_t count);

  TerrainParams params_;
  ShaderProgram program_, cardProgram_, depthProgram_;
  Mesh mesh_[kTreeKinds], shadowShape_[kTreeKinds], card_;  // the view's, the shadow pass's, the far trees'
  GLuint viewInstances_ = 0, shadowInstances_ = 0;
  std::size_t viewCapacity_ = 0, shadowCapacity_ = 0;
  bool ready_ = false;
  std::unordered_map<TileKey, std::vector<Tree>, TileKeyHash> tiles_;  // the finest tiles' trees
  struct Forest {
    std::vector<Tree> trees;
    glm::dvec3 origin{0.0};
    float minHeight = 0.0f, maxHeight = 0.0f;
  };
  std::unordered_map<TileKey, Forest, TileKeyHash> forests_;  // by their finest tile's key
  std::unordered_set<TileKey, TileKeyHash> drawnFinest_;
  std::size_t treesHeld_ = 0;
  std::vector<Instance> viewMesh_[kTreeKinds], cards_, shadowMesh_[kMaxShadowCascades][kTreeKinds], staging_;
  TreeBands bands_;
  int shadowCascades_ = 0;
  TreeDrawStats stats_;
};

}  // namespace sky
