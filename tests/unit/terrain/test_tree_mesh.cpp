// The trees' meshes (core/terrain/tree_mesh.h): indexing keeps every triangle as it was with each
// vertex once, and the shadow pass's coarse trees are a small share of the drawn ones' triangles,
// facing out, none facing down, and inside the tree the collisions know while filling its outline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/terrain/forest.h"
#include "core/terrain/tree_mesh.h"

namespace sky {
namespace {

constexpr TreeKind kKinds[] = {TreeKind::Conifer, TreeKind::Broadleaf};

// A tree of `kind` 20 m tall whose trunk is the meshes' (their trunks are built for these crowns).
Tree sampleTree(TreeKind kind) {
  Tree t;
  t.kind = kind;
  t.height = 20.0f;
  t.radius = (kind == TreeKind::Conifer ? 0.24f : 0.38f) * t.height;
  return t;
}

glm::vec3 inMetres(const TreeVertex& v, const Tree& t) { return {v.px * t.radius, v.py * t.height, v.pz * t.radius}; }

TEST(TreeMesh, IndexingKeepsEveryTriangleWithEachVertexOnce) {
  for (TreeKind kind : kKinds) {
    const std::vector<TreeVertex> triangles = buildTreeMesh(kind);
    const IndexedTreeMesh mesh = indexTreeMesh(triangles);
    ASSERT_EQ(mesh.indices.size(), triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      ASSERT_LT(mesh.indices[i], mesh.vertices.size());
      EXPECT_EQ(std::memcmp(&mesh.vertices[mesh.indices[i]], &triangles[i], sizeof(TreeVertex)), 0) << i;
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      for (std::size_t j = i + 1; j < mesh.vertices.size(); ++j) {
        EXPECT_NE(std::memcmp(&mesh.vertices[i], &mesh.vertices[j], sizeof(TreeVertex)), 0) << i << " " << j;
      }
    }
    // Smooth crowns and cones share their corners: fewer vertices than 0.6 a corner.
    EXPECT_LT(mesh.vertices.size() * 5, triangles.size() * 3) << static_cast<int>(kind);
  }
}

TEST(TreeMesh, TheShadowsTreesAreCoarseAndFillTheTreeTheCollisionsKnow) {
  for (TreeKind kind : kKinds) {
    const Tree t = sampleTree(kind);
    const std::vector<TreeVertex> drawn = buildTreeMesh(kind), shadow = buildTreeShadowMesh(kind);
    ASSERT_EQ(shadow.size() % 3, 0u);
    EXPECT_LE(shadow.size() * 4, drawn.size()) << static_cast<int>(kind);
    float widest = 0.0f, top = 0.0f;
    for (std::size_t i = 0; i < shadow.size(); i += 3) {
      const glm::vec3 a = inMetres(shadow[i], t), b = inMetres(shadow[i + 1], t), c = inMetres(shadow[i + 2], t);
      const glm::vec3 facing = glm::cross(b - a, c - a);
      const glm::vec3 centre = (a + b + c) / 3.0f;
      const glm::vec3 axis(0.0f, centre.y, 0.0f);
      EXPECT_GT(glm::dot(facing, centre - axis), 0.0f) << "triangle " << i / 3 << " faces in";
      EXPECT_GT(facing.y, -0.999f * glm::length(facing)) << "triangle " << i / 3 << " faces down";
      for (const glm::vec3& p : {a, b, c}) {
        // Within the collisions' tree (the broadleaf's lumps stand a tenth out of its ellipsoid).
        EXPECT_TRUE(treeContains(t, glm::dvec3(p), 0.1 * t.radius)) << p.x << " " << p.y << " " << p.z;
        widest = std::max(widest, std::sqrt(p.x * p.x + p.z * p.z));
        top = std::max(top, p.y);
      }
    }
    EXPECT_GT(widest, 0.85f * t.radius);
    EXPECT_GT(top, (kind == TreeKind::Conifer ? 0.99f : 0.85f) * t.height);  // a broadleaf's crown is round
  }
}

}  // namespace
}  // namespace sky
