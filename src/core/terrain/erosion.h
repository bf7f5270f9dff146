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
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/math/noise.h"
#include "core/terrain/continents.h"
#include "core/terrain/erosion_kernel.h"

namespace sky {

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

// Corners computed for earlier regions, kept for the next (neighbouring tiles share most of their
// corners, and a flight's point queries theirs): a memo of one Erosion's corners, which never
// changes a result. One per thread (TileScratch's); at most kMaxCorners, then it starts afresh.
class ErosionCorners {
 public:
  static constexpr std::size_t kMaxCorners = 1 << 16;
  void clear() { corners_.clear(); }
  std::size_t size() const { return corners_.size(); }

 private:
  friend class Erosion;
  struct Key {
    std::int64_t i, k;
    int octave;
    bool operator==(const Key& o) const { return i == o.i && k == o.k && octave == o.octave; }
  };
  struct Hash {
    std::size_t operator()(const Key& key) const {
      std::uint64_t h = static_cast<std::uint64_t>(key.i) * 0x9e3779b97f4a7c15ull;
      h ^= (static_cast<std::uint64_t>(key.k) + static_cast<std::uint64_t>(key.octave) * 0x632be59bd9b4e019ull) * 0xc2b2ae3d27d4eb4full;
      return static_cast<std::size_t>(h ^ (h >> 29));
    }
  };
  // Whose corners they are: the filter's and the land's addresses and seeds.
  const Erosion* owner_ = nullptr;
  const Continents* world_ = nullptr;
  std::uint32_t ownerSeed_ = 0, worldSeed_ = 0;
  std::unordered_map<Key, std::array<double, 4>, Hash> corners_;
};

class Erosion {
 public:
  static constexpr int kOctaves = 8;
  // Erosion octaves a point with `detailOctaves` of the continents' detail octaves evaluates.
  static int octavesFor(int detailOctaves) {
    const int n = detailOctaves - 2;
    return n < 0 ? 0 : n > kOctaves ? kOctaves : n;
  }
  // The continents' detail octaves that steer octave j (down to twice its spacing).
  static int steeringOctaves(int j) { return j + 1; }
  static double spacing(int j);   // metres between octave j's gullies
  static double cellSize(int j);  // metres: its lattice's cells
  // Points octave() takes at a time in `path`: a count is a multiple of it.
  static int lanes(SimdPath path);

  explicit Erosion(std::uint32_t seed);
  std::uint32_t seed() const { return seed_; }

  // The corners every erosion octave below `octaves` needs for points in [x0, x1] x [z0, z1]
  // (world metres), in `windows` (kOctaves of them): each corner's direction from the land and
  // the coarser octaves at it, computed in `path`'s lanes, a block of corners at a time; those
  // `memo` holds (when given) are taken from it, and those computed are added.
  void prepare(const Continents& world, double x0, double z0, double x1, double z1, int octaves, ErosionWindow* windows,
               ContinentsBlock& block, SimdPath path, ErosionCorners* memo = nullptr) const;
  // Octave j at `count` points (a multiple of lanes(path)) of a region `windows` were prepared
  // for, in `path`'s lanes: every path gives the same bits.
  void octave(int j, const ErosionWindow* windows, const double* x, const double* z, int count, const erosion_kernel::Out& out,
              SimdPath path) const;

  // The eroded world at a point: Continents::sample(x, z, detailOctaves) plus its erosion
  // octaves; `partials` (kDetailOctaves + 1, optional) as Continents::sample's, each with the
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

  Octave octaves_[kOctaves];
  std::uint32_t seed_;
};

}  // namespace sky
