// The continents preset's octaves in SIMD lanes: the hot loop of Continents::sample (per vertex 10
// derivative-damped detail octaves with second derivatives at level 0, and the continents', ranges',
// roughness and moisture octaves, continents.h), once per instruction set, over a block of points. The lattice lookup of each point (floor, cell hashes,
// corner gradients) stays scalar, outside the lanes; the lanes do the rest: the fade, the noise's
// jet, its turn to world axes, the roughness and the damping, the same IEEE operations in the same
// order per lane as Continents::sample (no fused multiply-add, a true division), so every path gives
// its bits; test_simd_paths.cpp compares them on large grids, 1e8 m out too.
//
// Plain pointers and numbers, as classic_kernel.h: a file compiled for AVX2 includes nothing else.
#pragma once

#include "core/terrain/classic_kernel.h"  // SimdPath
#include "core/terrain/erosion_kernel.h"

namespace sky::continents_kernel {

// One detail octave's constants: its turned lattice's fc, fs (continents.h) and the products the
// turn of the Hessian uses, as Continents::octave forms them; its amplitude in metres, and the
// damping's k (continents.cpp's kDamping).
struct OctaveTerms {
  double fc, fs;
  double fcfc, fsfs, twoFcFs, fcFs, fcfcMinusFsfs;  // fc fc, fs fs, (2 fc) fs, fc fs, fc fc - fs fs
  double amplitude;
  double damping;
};

// Each point's lattice lookup for the octave: its offsets tx, tz in the cell (t of latticeAxis)
// and the four corners' gradients (kGradX, kGradZ of corners 00, 10, 01, 11).
struct Lattice {
  const double* tx;
  const double* tz;
  const double* gx[4];
  const double* gz[4];
};

// What the lattice lookup in lanes needs of an octave (continents.h's Octave): its seed, turn and
// shift; and where it writes the Lattice.
struct LookUpTerms {
  unsigned seed;
  double fc, fs, shiftU, shiftV;
};
struct LatticeOut {
  double* tx;
  double* tz;
  double* gx[4];
  double* gz[4];
};

// Per point: the roughness jet (read), the damping's slope and curve and the height with its
// gradient so far (read and updated): Continents::sample's sx, sz, cxx, cxz, czz and out.
struct State {
  const double* roughness[6];  // value, ddx, ddz, dxx, dxz, dzz
  double* sx;
  double* sz;
  double* cxx;
  double* cxz;
  double* czz;
  double* value;
  double* ddx;
  double* ddz;
};

struct Kernel {
  int lanes;  // points per lane (doubles, or the lattice lookup's integers): the functions' counts are multiples of it
  // The lattice lookup of `count` points x, z in lanes, as Continents::lookUp does it per point; only
  // for cells below 2^31 in size (the caller checks). Null in paths without it (scalar, SSE2).
  void (*lookUp)(const LookUpTerms& octave, const double* x, const double* z, int count, const LatticeOut& out);
  // Continents::octave(o, x, z) of `count` points (no amplitude): jet[0..5] value, ddx, ddz,
  // dxx, dxz, dzz.
  void (*octave)(const OctaveTerms& octave, const Lattice& lattice, int count, double* const jet[6]);
  // One detail octave added to `count` points.
  void (*addOctave)(const OctaveTerms& octave, const Lattice& lattice, int count, const State& state);
  // One erosion octave (erosion_kernel.h) at `count` points x, z.
  void (*erode)(const erosion_kernel::Terms& octave, const double* x, const double* z, int count, const erosion_kernel::Out& out);
  // A row of `count` points blended from an erosion octave's lattice (erosion_kernel::Blend), to
  // the rows `to`.
  void (*blend)(const erosion_kernel::Blend& row, int count, const erosion_kernel::Rows& to);
  // A row of `count` lattice points' values and gradients, in order, to the rows `to`.
  void (*onLattice)(const double* value, const double* ddx, const double* ddz, int count, const erosion_kernel::Rows& to);
};

// The kernel of `path`; the scalar one where this build or CPU lacks it (simdPathAvailable).
const Kernel& kernelFor(SimdPath path);

extern const Kernel kScalar;
extern const Kernel kSse2;
extern const Kernel kAvx2;
extern const Kernel kSimd128;

}  // namespace sky::continents_kernel
