// Which terrain patches to draw for a continuous level of detail (CDLOD): a quadtree of tiles
// (level L: 128 m * 2^L, 32 cells each) where level L serves distances up to
// range_L = baseRange * 2^L. A node subdivides into its four children while its box comes
// nearer than the children's range; each drawn patch morphs its vertices towards the next
// coarser grid over the last `morphFraction` of its range, so neighbouring levels (never more
// than one apart) meet without cracks. Distance is sqrt(dx^2 + dz^2 + h^2), h being the eye's
// height above the ground under it: the same for selection and for the vertex shader's morph.
// A pure function of the eye, the frustum and which nodes are ready: no GL, no state.
#pragma once

#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/math/frustum.h"
#include "core/terrain/terrain.h"
#include "core/terrain/terrain_changes.h"  // DrawPatch

namespace sky {

struct LodParams {
  // Metres of level 0 (8 tiles): >= 2.83 tiles / (1 - morphFraction) for neighbours one level
  // apart, 4 m cells to 1 km; the triangles at 100 km scale with its square (docs/terrain.md).
  double baseRange = 1024.0;
  double morphFraction = 0.3;  // of the span between a level's range and the finer one's
};

// range_L; range_{-1} = 0.
double lodRange(const LodParams& lod, int level);
// The coarsest level needed for `viewMetres`: the smallest L with range_L >= viewMetres.
int lodTopLevel(const LodParams& lod, double viewMetres);
// [morphStart, morphEnd] of a level: the last morphFraction of [range_{L-1}, range_L].
DrawPatch lodPatch(const LodParams& lod, const TileKey& key);

// Nearest distance from the eye to a tile's square (xz), with the eye's height above ground.
double lodDistance(const TerrainParams& terrain, const TileKey& key, const glm::dvec3& eye, double eyeHeight);

struct LodQuery {
  glm::dvec3 eye{0.0};            // world position, metres
  double eyeHeight = 0.0;         // above the ground under the eye (>= 0)
  double viewMetres = 2048.0;     // roots: top-level nodes nearer than this
  const Frustum* frustum = nullptr;  // camera-relative (core/math/frustum.h); null: every direction
  // True when the node is ready to draw, with its height range (for the frustum test).
  std::function<bool(const TileKey&, float& minHeight, float& maxHeight)> ready;
};

struct LodSelection {
  // What to draw now: ready nodes only, never a node together with one of its descendants;
  // a node whose children in view are not all ready is drawn itself instead of them.
  std::vector<DrawPatch> draw;
  // Every node of the full selection tree in view (the patches it would draw if all were
  // ready, and their ancestors, which stand in while the finer ones are built), coarse
  // levels first, then nearest first.
  std::vector<TileKey> wanted;
  // The drawn patches cover every node in view: no hole, at whatever level (false while a
  // node is missing whose ancestors are not drawn either, as at the start).
  bool complete = true;
};

LodSelection selectLod(const TerrainParams& terrain, const LodParams& lod, const LodQuery& query);

}  // namespace sky
