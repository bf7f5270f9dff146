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

#include <cstdint>
#include <vector>

#include "core/math/noise.h"
#include "core/terrain/continents.h"

namespace sky {

// One cell of an octave: its centre (world metres), the unit direction across its slope (the
// stripes' phase runs along it) and the gullies' depth there (metres).
struct ErosionCell {
  double x = 0.0, z = 0.0;
  double acrossX = 1.0, acrossZ = 0.0;
  double depth = 0.0;
  double land = 0.0;   // the land's height at the corner, metres
  bool ready = false;  // computed when a point first needs it
};

// The cells of one octave that a region may need, row-major in the octave's skewed lattice:
// columns firstX.., rows firstZ...
struct ErosionWindow {
  std::int64_t firstX = 0, firstZ = 0;
  int columns = 0, rows = 0;
  std::vector<ErosionCell> cells;
};

// One octave's share at a point: metres and gradient; and the weighted mean of its corners'
// land heights (metres), the ground around the point at the octave's scale, for the colours.
struct ErosionSample {
  double value = 0.0, ddx = 0.0, ddz = 0.0;
  double surroundings = 0.0;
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

  explicit Erosion(std::uint32_t seed);

  // Room for the cells every erosion octave below `octaves` may need for points in [x0, x1] x
  // [z0, z1] (world metres), in `windows` (kOctaves of them); a cell is computed when first used.
  void prepare(double x0, double z0, double x1, double z1, int octaves, ErosionWindow* windows) const;
  // Octave j of `world`'s erosion at (x, z), from windows prepared for a region that holds the point.
  ErosionSample octaveAt(const Continents& world, int j, ErosionWindow* windows, double x, double z) const;

  // The eroded world at a point: Continents::sample(x, z, detailOctaves) plus its erosion
  // octaves; `partials` (kDetailOctaves + 1, optional) as Continents::sample's, each with the
  // erosion octaves of its own detail count. `crease`, when given, gets colourCrease of the
  // octaves of `creaseDetailOctaves` detail octaves.
  NoiseSample sample(const Continents& world, double x, double z, int detailOctaves, NoiseSample* partials = nullptr, double* crease = nullptr,
                     int creaseDetailOctaves = Continents::kColourOctaves) const;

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
  const ErosionCell& cell(const Continents& world, int j, ErosionWindow* windows, std::int64_t i, std::int64_t k) const;

  Octave octaves_[kOctaves];
};

}  // namespace sky
