// One tree as the forests (forest.h) place it and a finest-level tile (TileMesh) carries it.
#pragma once

#include <cstdint>

#include "core/config/named.h"

namespace sky {

// --trees: how far the forests are drawn, in what (off: not placed either). forest.cpp names them.
enum class TreeQuality { Auto, Off, Low, High };
// Every quality and its name in flags, URL parameters and the settings file.
inline constexpr Named<TreeQuality> kTreeQualities[] = {
    {TreeQuality::Auto, "auto"}, {TreeQuality::Off, "off"}, {TreeQuality::Low, "low"}, {TreeQuality::High, "high"}};
inline const char* treeQualityName(TreeQuality q) { return nameIn(kTreeQualities, q); }

// Where each of a tree's representations is drawn (metres from the eye, over the ground): the
// meshes to meshEnd, fading into the cards from meshFade; the cards to cardEnd, thinning out
// from thinFrom (the trees left wider) and all fading out from cardFade.
struct TreeBands {
  float meshFade = 350.0f, meshEnd = 450.0f;
  float thinFrom = 900.0f;
  float cardFade = 1600.0f, cardEnd = 2000.0f;
  int shadowCascades = 2;  // the first cascades the near trees cast into
};
// --trees low or high (off: nothing drawn; auto is resolved before).
inline TreeBands treeBands(TreeQuality quality) {
  TreeBands b;
  if (quality == TreeQuality::Low) {
    b.meshFade = 160.0f;
    b.meshEnd = 240.0f;
    b.thinFrom = 500.0f;
    b.cardFade = 900.0f;
    b.cardEnd = 1200.0f;
    b.shadowCascades = 1;
  }
  return b;
}

enum class TreeKind : std::uint8_t { Conifer = 0, Broadleaf = 1 };
inline constexpr int kTreeKinds = 2;

// One tree, relative to its tile's origin (TileMesh::origin): 32 bytes.
struct Tree {
  float x = 0.0f, z = 0.0f;  // metres from the tile's origin
  float base = 0.0f;         // height of the trunk's foot: on the finest level's surface, sunk
  float coarseBase = 0.0f;   // the same on the next coarser level's surface
  float height = 0.0f;       // metres, foot to top
  float radius = 0.0f;       // the crown's widest radius, metres
  float yaw = 0.0f;          // radians
  TreeKind kind = TreeKind::Conifer;
  std::uint8_t tint = 0;     // the foliage's shade, darker (0) to lighter (255)
  std::uint8_t pad[2] = {};
};
static_assert(sizeof(Tree) == 32, "Tree is kept per tile and copied as is");

}  // namespace sky
