// Forests: where trees grow, from the world alone. The land is cut into square cells of two
// finest-level grid cells (8 m); each cell holds at most one tree, decided at the cell's centre,
// which is a vertex of the finest tiles, from what the world has there: its height, its normal
// and its moisture. Whether there is a tree, where in the cell, its kind, size, turn and tint come
// from a hash of the seed and the cell (no global state), so a tile's trees (plantTrees, on the
// tile builder's threads) and a flight's collisions (Forest, from point queries of the height
// function) are the same trees, bit for bit, on every target.
//
// Each tree stands on the plane through its cell's centre with the ground's normal there (and on
// the next coarser level's, which the far half of the finest level morphs towards), sunk a little
// so its trunk never floats over the drawn surface between vertices.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "core/terrain/terrain.h"

namespace sky {

// What the world has at a cell's centre, as a finest-level tile vertex holds it.
struct ForestGround {
  float height = 0.0f;
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  float moisture = 0.5f;  // 0..1, as the vertex keeps it (one byte)
  float coarseHeight = 0.0f;
  glm::vec3 coarseNormal{0.0f, 1.0f, 0.0f};
};

namespace forest {
inline constexpr float kSink = 0.5f;            // metres the foot goes under the plane it stands on
inline constexpr float kTallest = 32.0f;        // metres: no tree is taller
inline constexpr float kConiferCrownFoot = 0.12f;   // of the height: where a conifer's crown starts
inline constexpr float kBroadleafCrownFoot = 0.30f; // and a broadleaf's
inline constexpr float kBroadleafCrownCentre = 0.62f;
inline constexpr float kBroadleafCrownHalf = 0.34f; // of the height: its crown's vertical half-axis
inline constexpr float kTrunkRadius = 0.035f;   // of the height
inline constexpr float kWidest = 0.7f;          // of a cell: the widest crown's radius
}  // namespace forest

// Metres on a side of a forest cell: two of the finest tiles' cells.
double forestCell(const TerrainParams& params);

// How likely a cell holds a tree, 0..1. continents: where the colours say woodland (moisture from
// about 0.42) and forest (0.6 and wetter), thinning towards the tree line (1500 - 1800 m with the
// moisture) and to nothing above it, on sand, under the sea and on slopes too steep to hold soil
// (before the colours show rock). classic: its grass band (4 - 26 m), gentle slopes only.
// `steepness` is 1 - normal.y.
float forestDensity(TerrainPreset preset, float height, float steepness, float moisture);

// The tree of world cell (cx, cz) (its centre at ((cx + 0.5) * cell, (cz + 0.5) * cell)), given the
// ground at the centre; x and z are relative to the centre. False: the cell has none.
// `cell` is forestCell's.
bool treeOfCell(std::uint32_t seed, TerrainPreset preset, float cell, std::int64_t cx, std::int64_t cz,
                const ForestGround& ground, Tree& out);

// The trees of a finest-level tile (level 0), from its vertices; nothing for a coarser one.
void plantTrees(std::uint32_t seed, const TerrainParams& params, TileMesh& mesh);

// True when `offset` (from the tree's foot, metres) is inside its trunk or crown grown by `margin`.
bool treeContains(const Tree& tree, const glm::dvec3& offset, double margin);

// A tree in world coordinates: the foot (x, base, z).
struct WorldTree {
  glm::dvec3 foot{0.0};
  Tree tree;
};

// A flight's trees: the same trees as the tiles', found from point queries of the height function
// (Terrain::sample, moistureAt), with the cells asked before kept. Not thread-safe: one per flight.
class Forest {
 public:
  explicit Forest(std::shared_ptr<const Terrain> terrain);

  // The tree of world cell (cx, cz), if it has one.
  bool treeOfCell(std::int64_t cx, std::int64_t cz, WorldTree& out) const;
  // The trees whose cell's centre is within `radius` (plus a cell) of (x, z).
  void treesNear(double x, double z, double radius, std::vector<WorldTree>& out) const;
  // True when p is inside a tree (grown by `margin`). Cheap above the tallest tree.
  bool hit(const glm::dvec3& p, double margin) const;
  double cell() const { return cell_; }

 private:
  struct Cell {
    bool has = false;
    WorldTree tree;
  };
  std::shared_ptr<const Terrain> terrain_;
  double cell_ = 8.0;
  mutable std::unordered_map<TileKey, Cell, TileKeyHash> cells_;  // level unused; cleared when large
};

}  // namespace sky
