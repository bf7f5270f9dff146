// The trees' meshes (forest.h places them): procedural, in a unit space the renderer scales per
// tree: y from the foot (0) to the top (1) of the tree's height, x and z in crowns' radii. Normals
// are the unit space's (the renderer divides them by the scale and normalises). Colour: the bark,
// or (alpha 255) the foliage, which each tree's tint shades. The shapes are the collisions' too
// (forest.h's treeContains): a conifer's crown is a stack of cones inside its cone, a broadleaf's a
// lumpy ellipsoid about its crown's centre.
#pragma once

#include <cstdint>
#include <vector>

#include "core/terrain/tree.h"

namespace sky {

struct TreeVertex {
  float px, py, pz;
  float nx, ny, nz;
  std::uint8_t r, g, b, a;  // sRGB; a: 255 foliage, 0 bark
};
static_assert(sizeof(TreeVertex) == 28, "TreeVertex is uploaded as is");

// Triangles (three vertices each, counter-clockwise from outside) of a tree of `kind`.
std::vector<TreeVertex> buildTreeMesh(TreeKind kind);
// The shadow pass's tree of `kind`: the same outline in far fewer triangles (a conifer's crown one
// cone, a broadleaf's one coarse ellipsoid, thin trunks), none facing down, for the sun sees none.
std::vector<TreeVertex> buildTreeShadowMesh(TreeKind kind);

// A triangle list as vertices, each once, and three indices a triangle (the same triangles).
struct IndexedTreeMesh {
  std::vector<TreeVertex> vertices;
  std::vector<std::uint16_t> indices;
};
IndexedTreeMesh indexTreeMesh(const std::vector<TreeVertex>& triangles);

// The far trees' card: one upright quad, x in [-1, 1], y in [0, 1] (z = 0, normal +z), which the
// renderer turns to face the eye; both kinds (the shader cuts the outline).
std::vector<TreeVertex> buildTreeCard();

}  // namespace sky
