// The erosion filter's octave in SIMD lanes (erosion.h): the blend of a point's three corners'
// stripes, the hot loop of an eroded tile (up to 8 octaves a vertex). Plain pointers and
// numbers, as continents_kernel.h, which carries it in each instruction set's Kernel.
#pragma once

#include <cstdint>

namespace sky::erosion_kernel {

// The simplex lattice's skew and unskew (as in 2D simplex noise): skewed (i, k) is world
// ((i - (i + k) kUnskew), (k - (i + k) kUnskew)) cells, neighbours 0.816 cells apart; a point lies
// in one triangle of three corners.
constexpr double kSkew = 0.36602540378443864676, kUnskew = 0.21132486540518711775;
// A corner's weight (kReach - d^2)^3 (d in cells) reaches 0.707 cells: a point sees its triangle's
// corners only, the nearest with a weight of at least 0.02.
constexpr double kReach = 0.5;
// Stripes (gullies) a cell spacing holds: more keeps each corner's stripes straight for longer,
// fewer lets them bend with the coarser gullies sooner.
constexpr double kStripesPerCell = 2.0;
// The phasor's blend is normalised softly, by |(c, s)|^2 + kSoft weights^2, so corners out of
// phase fade smoothly instead of dividing by zero.
constexpr double kSoft = 0.04;

// One octave: its lattice's offset (metres), 1 / its cell's size, the stripes a metre across the
// slope; and its window of corners, four doubles a cell (the unit direction across the slope x,
// z, the gullies' depth in metres, the land's height in metres), row-major from skewed cell
// (firstX, firstZ), `columns` cells a row. Every corner of a point's triangle lies in the window;
// those farther than sqrt(kReach) cells from it may hold any finite numbers (their weight is 0).
struct Terms {
  double shiftX, shiftZ, inverse, phaseScale;
  double firstX, firstZ, columns;
  const double* corners;
};

// Per point: the octave's metres and gradient; and, where not null, the weighted mean of its
// corners' land heights (the ground around the point at the octave's scale, for the colours).
struct Out {
  double* value;
  double* ddx;
  double* ddz;
  double* surroundings;
};

// A row of points blended from their lattice columns (erosion.h): each point's weights along x
// (the cubic Hermite ones of its place t in its column: a0, a1, b0, b1 and their derivatives da0,
// da1, db0, db1), t itself, its lattice column, and each lattice column's terms at the row, four
// doubles (the value, its z derivative, the x derivative, that's z derivative); h the lattice's
// spacing in metres, perH its inverse (powers of two).
struct Blend {
  const double* weight[8];
  const double* place;
  const std::int32_t* cell;
  const double* columns;
  double h, perH;
};

// Where a row of points' octave goes: to each of `count` targets, its value row and, where not
// null, its d/dx and d/dz rows, added to what they hold (`add`) or written there.
struct Rows {
  static constexpr int kMost = 4;
  double* value[kMost];
  double* ddx[kMost];
  double* ddz[kMost];
  int count;
  bool add;
};

}  // namespace sky::erosion_kernel
