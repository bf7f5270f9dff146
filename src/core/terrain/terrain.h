// The terrain: one height function, the preset's (terrain_preset.h: the original design's FBM of
// seeded Perlin noise, or continents.h), used by the mesh builder, the collision query and the
// tests, and the square tiles the endless world is cut into.
//
// World axes: x east, y up, z south; metres; double precision for world positions.
// Tiles carry a level (size doubles per level) so a quadtree LOD can reuse the same store.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/math/noise.h"
#include "core/terrain/airfields.h"
#include "core/terrain/classic_kernel.h"
#include "core/terrain/continents.h"
#include "core/terrain/erosion.h"
#include "core/terrain/terrain_preset.h"
#include "core/terrain/tree.h"

namespace sky {

struct TerrainParams {
  // The world's height function and colours. This struct's default is the original design's
  // (what the reference generators in tests/support describe); the app's is Settings::terrain.
  TerrainPreset preset = TerrainPreset::Classic;
  FbmParams fbm;  // classic's octaves
  bool erosion = false;  // continents: the erosion filter's gullies and spurs (erosion.h); classic has none
  bool trees = false;    // the finest tiles carry their forest (forest.h's plantTrees)
  bool airfields = false;  // continents: runways on levelled ground (airfields.h); classic has none
  // Cells along each side of a tile (vertices: cellsPerTile + 1): 128 m tiles at level 0, small
  // enough that the level of detail's patches hug the view (lod_selection.h).
  int cellsPerTile = 32;
  double cellSize = 4.0;  // metres per cell at level 0
};

struct TileKey {
  int level = 0;
  std::int64_t x = 0;  // tile column: world x in [x * size, (x + 1) * size)
  std::int64_t z = 0;
  bool operator==(const TileKey& o) const { return level == o.level && x == o.x && z == o.z; }
  bool operator!=(const TileKey& o) const { return !(*this == o); }
};

// The level of a key that names a finest tile's forest alone (Terrain::plantForest): the trees
// beyond the finest patches, streamed and built like tiles.
inline constexpr int kForestLevel = -1;

struct TileKeyHash {
  std::size_t operator()(const TileKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9e3779b97f4a7c15ull;
    h ^= static_cast<std::uint64_t>(k.z) * 0xc2b2ae3d27d4eb4full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.level) * 0x165667b19e3779f9ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// Edge length of a tile of `level` in metres.
double tileSize(const TerrainParams& p, int level);
// The tile of `level` that holds world point (x, z) (floor division, negatives included).
TileKey tileAt(const TerrainParams& p, double x, double z, int level = 0);
// World position of a tile's corner with the smallest x and z (y = 0).
glm::dvec3 tileOrigin(const TerrainParams& p, const TileKey& key);

// One vertex of a tile (the GPU keeps it as a texel, tile_texels.h): position relative to the
// tile origin, unit normal, sRGB colour, and what the next coarser level's mesh has at this point:
// its height and its normal's x and z (the level-of-detail morph blends towards them).
struct TerrainVertex {
  float px, py, pz;
  float nx, ny, nz;
  std::uint8_t r, g, b, a;  // the land colour under the beach (terrain_colour.h); a: the moisture (continents)
  float coarseHeight;
  float coarseNx = 0.0f, coarseNz = 0.0f;
};

// The coarse height of vertex (column c, row r) of a tile of `cells` cells: the next coarser
// grid (every other vertex) as buildTileIndices triangulates it, from the next level's heights
// at this tile's vertices (row-major, (cells + 1)^2; for classic the tile's own). Even/even: its
// own; odd along one axis: the mean of its two neighbours along it; odd/odd: the mean of the
// ends of the coarse cell's diagonal, which runs from (c + 1, r - 1) to (c - 1, r + 1).
float coarseHeightAt(const std::vector<float>& nextLevelHeights, int cells, int c, int r);

struct TileMesh {
  TileKey key;
  glm::dvec3 origin{0.0};          // world position of vertex (0, 0) before its height
  std::vector<TerrainVertex> vertices;  // (cells + 1)^2, row-major in z then x
  float minHeight = 0.0f, maxHeight = 0.0f;
  std::vector<Tree> trees;  // level 0: its forest (forest.h's plantTrees, on the builder's threads)
};

// Two triangles per cell, counter-clockwise seen from above, for a tile of `cells` cells.
std::vector<std::uint16_t> buildTileIndices(int cells);

// Reusable buffers for building tiles: one per worker thread, no allocation per tile.
struct TileScratch {
  std::vector<double> value, ddx, ddz;
  // Classic, per octave: the lattice axes of the columns and rows (classic_kernel::AxisArrays),
  // each column's corner index, the corner gradients of a row of cells and the column terms for
  // it; then the kernel's per-vertex results (rows padded to a multiple of classic_kernel::kColumnBlock).
  std::vector<double> axes, cornerGradients, columnTerms;
  std::vector<std::int32_t> corners;
  std::vector<float> height, nx, ny, nz;
  std::vector<std::uint32_t> rgba;
  std::vector<float> coarseHeights;  // the next level's height at each vertex
  std::vector<double> coarseDdx, coarseDdz;  // continents: the next level's gradient
  // Continents: the colours' height, gradient and moisture per vertex.
  std::vector<double> tintValue, tintDdx, tintDdz;
  std::vector<float> moisture;
  std::vector<double> coarseValue;  // continents: the next level's height (before it is a float)
  std::vector<float> crease;        // eroded continents: the colours' crease (Erosion::colourCrease)
  std::vector<float> sediment;      // eroded continents: the colours' sediment (Erosion::colourSediment)
  ErosionGrid erosionGrid;        // eroded continents: each erosion octave's lattice and corners for the tile
  ErosionCorners erosionCorners;  // eroded continents: the corners of the tiles built before
  // Eroded continents: the land around each vertex (octave 0's), the crease's sum.
  std::vector<double> erosionSurroundings, erosionCrease;
  std::vector<ContinentsBlock> continentsBlock;  // one: the points in flight (Continents::sampleBlock)
  std::vector<Airfield> airfields;    // the airfields near the tile (Terrain::levelAirfields)
  std::vector<std::uint8_t> clearing;  // 1 where an airfield's clearing keeps the forest out
};

class Terrain;

// Where a flight starts in a world whose origin may be sea: the first point of a square spiral
// of `step` metres around (x, z), out to `radius`, whose ground is land between `lowest` and
// `highest` metres ((x, z) itself when it is) and, given a unit `facing` (x, z), whose view
// that way is land too (1 to 8 km ahead above sea level), so a flight does not start looking
// out to sea. y is the ground there. None found: (x, z).
glm::dvec3 landNear(const Terrain& terrain, double x, double z, double lowest = 30.0, double highest = 600.0,
                    double step = 500.0, double radius = 100000.0, glm::dvec2 facing = glm::dvec2(0.0));

// The default start (no --pos) for a flight heading `headingRadians` (0 east, pi/2 south): above
// the origin in classic (the original design's start), the nearest land to it facing land in
// the continents. y is 0: the simulation lifts the plane clear of the ground there and ahead.
glm::dvec3 defaultStart(const Terrain& terrain, double headingRadians);

class Terrain {
 public:
  Terrain(std::uint32_t seed, const TerrainParams& params = {});

  std::uint32_t seed() const { return fbm_.seed(); }
  const TerrainParams& params() const { return params_; }

  // Height in metres and its gradient at a world point: the function the finest tiles are built
  // from, and what the flight collides with.
  NoiseSample sample(double x, double z) const { return sampleAtLevel(x, z, 0); }
  double heightAt(double x, double z) const { return sample(x, z).value; }
  glm::vec3 normalAt(double x, double z) const;
  // The height function as a tile of level-of-detail `level` evaluates it: the continents leave
  // out the detail octaves finer than the level's grid can show (Continents::detailOctavesAt), so
  // a coarse tile costs less, and so do the erosion's (Erosion::octavesFor); classic evaluates all
  // its octaves at every level. Level 0 is sample().
  NoiseSample sampleAtLevel(double x, double z, int level) const;
  // The continents' moisture in [0, 1] (terrain_colour.h); classic has none (0.5). An airfield's
  // clearing is 0, so no forest grows there.
  double moistureAt(double x, double z) const;
  // The airfields whose ground or clearing reaches into [minX, maxX] x [minZ, maxZ] (none
  // without params().airfields).
  void airfieldsNear(double minX, double minZ, double maxX, double maxZ, std::vector<Airfield>& out) const;

  // Builds the mesh of one tile. Heights equal sampleAtLevel(key.level) bit for bit at every
  // vertex, the coarse heights the next level's (terrain.h's coarseHeightAt). Classic computes
  // its octaves' lattice axes once per row and column instead of per vertex (its lattices are
  // axis-aligned); continents, whose lattices are turned, evaluates each vertex, and takes its
  // colours from Continents::kColourOctaves octaves. Both run their hot loops in the fastest SIMD
  // path this build and CPU have (bestSimdPath), or in `path`: classic all its octaves
  // (classic_kernel.h), continents its detail octaves (continents_kernel.h); every path gives
  // the same bits.
  void buildTile(const TileKey& key, TileMesh& out, TileScratch& scratch) const {
    buildTile(key, out, scratch, path_);
  }
  void buildTile(const TileKey& key, TileMesh& out, TileScratch& scratch, SimdPath path) const;
  // Heights of a grid of columns x rows points about (x0 + c * step, z0 + r * step), row-major, as a
  // tile of `level` has them, in tile-sized blocks of kGridBlock x kGridBlock points (a grid of
  // whole blocks wastes none). Each point is its block's corner plus its index in the block times
  // `step`, as a tile forms its vertices: sampleAtLevel's bits there, and within a rounding of
  // x0 + c * step where the sums are not exact.
  static constexpr int kGridBlock = 65;
  void sampleGrid(double x0, double z0, double step, int columns, int rows, int level, std::vector<double>& heights,
                  TileScratch& scratch) const;
  // The forest of a finest tile (key.level is taken as 0) without the tile: the trees plantTrees
  // gives the finest tile, bit for bit, from its cells' centres alone (a quarter of its vertices),
  // standing on the finest level only (coarseBase = base). out.key is the key asked for; out has
  // no vertices, and its height range is the trees' (feet to tops).
  void plantForest(const TileKey& key, TileMesh& out, TileScratch& scratch) const;

 private:
  void buildClassicTile(const TileKey& key, TileMesh& out, TileScratch& s, SimdPath path) const;
  void sampleClassicTile(const glm::dvec3& origin, double step, const classic_kernel::Kernel& kernel,
                         TileScratch& s) const;
  // A square of n x n points from `origin`, `step` metres apart, as a tile of `level` samples them.
  void sampleContinentsTile(const glm::dvec3& origin, double step, int n, int level, SimdPath path, TileScratch& s) const;
  void erodeContinentsTile(const glm::dvec3& origin, double step, int n, int level, SimdPath path, TileScratch& s) const;
  // The same square levelled under the airfields near it (the heights, the next level's and the
  // colours', the erosion's crease and sediment faded on the flat), and s.clearing marked.
  void levelAirfields(const glm::dvec3& origin, double step, int n, TileScratch& s) const;
  // The height function without the airfields: what they are placed on.
  NoiseSample landAtLevel(double x, double z, int level) const;

  TerrainParams params_;
  Fbm fbm_;
  Continents continents_;
  Erosion erosion_;
  Airfields airfields_;
  SimdPath path_ = bestSimdPath();
};

}  // namespace sky
