// The continents' erosion filter (--erosion on): gullies down every slope steep enough for water
// to run, with spurs between them, evaluated per point with no global state, so the world stays
// endless and its tiles independent.
//
// Octave j (spacing 2 km / 2^j, 2 km down to 15.6 m) lays stripes along the downhill direction: a
// simplex lattice of cells of twice that spacing, each corner holding the direction water runs there (the
// slope of the height so far: the land with the detail octaves down to twice the spacing, plus
// the coarser erosion octaves, so the finer gullies run into the coarser ones and branch) and a
// depth (from the land's own slope: none on flat ground, valley floors and summits, none below
// the sea). A point blends its triangle's three corners' stripes, each anchored at its corner, as
// phasors (c, s) with radial weights, and keeps the blend's phase: c / |(c, s)|. So the stripes
// bend with the slope and stay one stripe wide where two cells meet (the idea of Rune
// Skovbo Johansen's Phacelle noise and erosion filter, 2025, written here for this world).
//
// The cross-section is 1 - 2 sqrt((1 - stripe) / 2): sharp spurs between rounded gully beds.
// Every cell's direction and depth are constants of the cell, so the filter's gradient is exact
// (the blend's derivative). The wave is a smoothstep, not a cosine: plain IEEE arithmetic
// in one fixed order, floor and sqrt the only functions, as noise.h: bit-identical natively and
// in WebAssembly. The level of detail keeps its rule: with d detail octaves a point has
// octavesFor(d) = d - 2 erosion octaves (at most kOctaves), so a tile evaluates only the gullies its
// grid can show (about four of its cells a gully or more), and its next level's heights are its own
// partial sums.
//
// Octave j is that filter sampled on a square lattice of latticeSpacing(j) = 512 m / 2^j (four
// points a gully) and, between its points, the bicubic Hermite blend of the values and gradients
// at the four around (C1: heights and normals continuous; the gradient is the blend's own; on a
// lattice line, the blend along it alone, which is what the full blend gives there). That
// lattice is the grid of the level whose finest octave j is, and twice, four times... coarser than
// the finer levels' grids: a tile evaluates the filter at about 1.3 points a vertex whatever its
// octaves, and blends the rest. A point gives the tile's bits: the same blend in the same order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/math/noise.h"
#include "core/terrain/continents.h"
#include "core/terrain/erosion_kernel.h"

namespace sky {

// A rectangle of world metres, [x0, x1] x [z0, z1].
struct ErosionRegion {
  double x0 = 0.0, z0 = 0.0, x1 = 0.0, z1 = 0.0;
};

// The corners of one octave that a region needs, row-major in the octave's skewed lattice:
// columns firstX.., rows firstZ..; four doubles a cell (erosion_kernel::Terms: the direction
// across the slope, the gullies' depth, the land's height), zeros where no point of the region
// reaches.
struct ErosionWindow {
  std::int64_t firstX = 0, firstZ = 0;
  int columns = 0, rows = 0;
  std::vector<double> corners;
};

class Erosion;

// Whose corners or lattices a memo holds: the filter's and the land's addresses and seeds (an
// address alone may be a new filter's, after the old one went).
struct ErosionOwner {
  const Erosion* erosion = nullptr;
  const Continents* world = nullptr;
  std::uint32_t erosionSeed = 0, worldSeed = 0;
  bool operator==(const ErosionOwner& o) const {
    return erosion == o.erosion && world == o.world && erosionSeed == o.erosionSeed && worldSeed == o.worldSeed;
  }
};

// Corners computed for earlier regions, kept for the next (neighbouring tiles share most of their
// corners, and a flight's point queries theirs): a memo of one Erosion's corners, which never
// changes a result. One per thread (TileScratch's): a direct-mapped table of kSlots corners, a
// corner replacing the one in its slot; clear() empties it at once (a new generation).
class ErosionCorners {
 public:
  static constexpr std::size_t kSlots = std::size_t{1} << 14;
  void clear() {
    if (++generation_ == 0) {  // after 2^32 generations: empty every slot for real
      slots_.assign(slots_.size(), Slot{});
      generation_ = 1;
    }
  }

 private:
  friend class Erosion;
  struct Slot {
    std::int64_t i = 0, k = 0;
    std::uint32_t octave = 0, generation = 0;  // generation 0: never filled
    double corner[4] = {};
  };
  static std::size_t slotOf(std::int64_t i, std::int64_t k, int octave) {
    std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9e3779b97f4a7c15ull;
    h ^= (static_cast<std::uint64_t>(k) + static_cast<std::uint64_t>(octave) * 0x632be59bd9b4e019ull) * 0xc2b2ae3d27d4eb4full;
    return static_cast<std::size_t>(h ^ (h >> 31)) & (kSlots - 1);
  }
  ErosionOwner owner_;
  std::uint32_t generation_ = 1;
  std::vector<Slot> slots_;
};

// Per octave, its lattice's points around a grid of n x n points x0 + c step, z0 + r step, the
// filter there, and the blend's terms (Erosion::prepareGrid, octaveOnGrid).
struct ErosionGrid {
  struct Lattice {
    std::int64_t firstX = 0, firstZ = 0;  // lattice indices (multiples of latticeSpacing)
    int columns = 0, rows = 0;
    std::vector<double> x, z, value, ddx, ddz, surroundings;  // row-major, padded to whole lanes
  };
  double x0 = 0.0, z0 = 0.0, step = 0.0;
  int n = 0, octaves = 0;
  SimdPath path = SimdPath::Scalar;
  // Whose lattices they are: the next grid of the same keeps the coarse octaves whose lattice
  // points are the same (neighbouring tiles, a flight's point queries). forget() drops them.
  ErosionOwner owner;
  void forget() { owner = {}; }
  ErosionWindow windows[8];
  Lattice lattice[8];
  std::vector<double> basis;        // each grid column's blend weights along x and its place t: 9 arrays
  std::vector<std::int32_t> cell;   // its lattice column, from the lattice's first
  std::vector<double> columnTerms;  // a row's terms of each lattice column, 4 each
};

// Where octaveOnGrid puts an octave's share, row-major: heights and, where not null, gradients.
struct ErosionSum {
  double* value;
  double* ddx;
  double* ddz;
};

class Erosion {
 public:
  static constexpr int kOctaves = 8;
  // Erosion octaves a point with `detailOctaves` of the continents' detail octaves evaluates.
  static int octavesFor(int detailOctaves) {
    const int n = detailOctaves - 2;
    return n < 0 ? 0 : n > kOctaves ? kOctaves : n;
  }
  // The land's detail octaves under the gullies where a point has `detailOctaves` (Continents'):
  // down to 62 m (7 of 10); below that the gullies are its detail, where bumps would be noise.
  static constexpr int kLandOctaves = 7;
  static int landOctaves(int detailOctaves) { return detailOctaves < kLandOctaves ? detailOctaves : kLandOctaves; }
  // The continents' detail octaves that steer octave j (down to twice its spacing).
  static int steeringOctaves(int j) { return landOctaves(j + 1); }
  static double spacing(int j);   // metres between octave j's gullies
  static double cellSize(int j);  // metres: its lattice's cells
  // Metres between the points of octave j's lattice: 512 m / 2^j.
  static double latticeSpacing(int j);
  // Points filter() takes at a time in `path`: a count is a multiple of it.
  static int lanes(SimdPath path);

  explicit Erosion(std::uint32_t seed);
  std::uint32_t seed() const { return seed_; }

  // The corners every erosion octave j below `octaves` needs for the filter at points in
  // `regions[j]` (each holding the finer octaves' regions), in `windows` (kOctaves of them):
  // each corner's direction from the land and the coarser octaves at it, computed in `path`'s
  // lanes, a block of corners at a time; those `memo` holds (when given) are taken from it, and
  // those computed are added.
  // Octaves below `first` keep their windows (prepared before for the same regions and octaves).
  void prepare(const Continents& world, const ErosionRegion* regions, int octaves, ErosionWindow* windows, ContinentsBlock& block,
               SimdPath path, ErosionCorners* memo = nullptr, int first = 0) const;
  // The filter of octave j (not blended from its lattice) at `count` points (a multiple of
  // lanes(path)) of the region `windows` were prepared for, in `path`'s lanes: every path gives
  // the same bits.
  void filter(int j, const ErosionWindow* windows, const double* x, const double* z, int count, const erosion_kernel::Out& out,
              SimdPath path) const;

  // A grid of n x n points x0 + c step, z0 + r step (c, r from 0): its erosion octaves below
  // `octaves` at their lattices' points, in `grid` (the coarse ones kept from the grid before
  // where their lattice points are the same).
  void prepareGrid(const Continents& world, double x0, double z0, double step, int n, int octaves, ErosionGrid& grid,
                   ContinentsBlock& block, SimdPath path, ErosionCorners* memo = nullptr) const;
  // Octave j at the grid's points, added to each of `sums` (`add`) or written to them; and where
  // `surroundings` is not null, octave 0's land around each point (blended from the lattice's,
  // for the colours).
  void octaveOnGrid(int j, ErosionGrid& grid, const ErosionSum* sums, int sumCount, bool add, double* surroundings) const;

  // The eroded world at a point: Continents::sample(x, z, landOctaves(detailOctaves)) plus its
  // erosion octaves (octavesFor(detailOctaves)); `partials` (kDetailOctaves + 1, optional) as Continents::sample's, each with the
  // erosion octaves of its own detail count. `crease`, when given, gets colourCrease of the
  // octaves of `creaseDetailOctaves` detail octaves.
  NoiseSample sample(const Continents& world, double x, double z, int detailOctaves, NoiseSample* partials = nullptr, double* crease = nullptr,
                     int creaseDetailOctaves = Continents::kColourOctaves, SimdPath path = SimdPath::Scalar) const;

  // The colours' reading of a point's first `octaves` erosion octaves: their sum over the deepest
  // they could be, in [-1, 1] (-1: the bed of a gully on a steep slope; 0: flat ground).
  static double colourCrease(double sum, int octaves);
  // Where sediment lies, 0..1: flat ground (`slope`) well below the land around it
  // (`surroundings`, octave 0's: within about 3 km), a valley's floor rather than a plain's or a
  // summit's.
  static double colourSediment(double height, double slope, double surroundings);

 private:
  struct Octave {
    double spacing, inverse;  // the cell's size in metres, 1 / metres
    double phaseScale;        // stripes a metre across the slope
    double shiftX, shiftZ;    // the lattice's offset, metres
    double depth;             // metres of gully per unit of slope (kDepth times the spacing)
  };
  void skewedCell(int j, double x, double z, std::int64_t& i, std::int64_t& k) const;
  erosion_kernel::Terms terms(int j, const ErosionWindow& window) const;
  ErosionOwner identity(const Continents& world) const { return {this, &world, seed_, world.seed()}; }

  Octave octaves_[kOctaves];
  std::uint32_t seed_;
};

}  // namespace sky
