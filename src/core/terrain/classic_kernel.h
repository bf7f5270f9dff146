// The classic preset's tile in SIMD lanes: the hot loops of Terrain::buildTile (the octaves' lattice
// axes and per-column terms, then height, analytic gradient, normal and colour per vertex), once
// per instruction set. Every path does the same IEEE operations in the same order per lane as
// the scalar one (no fused multiply-add, no approximate reciprocals, the hashes outside the lanes),
// so all give the same bits; the unit test test_simd_paths.cpp compares them on large grids, 1e8 m
// out too.
//
// The interface is plain pointers and numbers: a file compiled for AVX2 includes nothing else
// (no inline library code built for AVX2 that the linker could pick for a CPU without it).
#pragma once

#include <cstdint>

#include "core/config/named.h"

namespace sky {

// The instruction sets the classic kernel is written for. A build has those of its target
// (x86-64: scalar, SSE2 and AVX2, the last used only where the CPU has it; WebAssembly: scalar
// and SIMD128); other targets have the scalar path.
enum class SimdPath { Scalar, Sse2, Avx2, Simd128 };

inline constexpr Named<SimdPath> kSimdPaths[] = {
    {SimdPath::Scalar, "scalar"}, {SimdPath::Sse2, "SSE2"}, {SimdPath::Avx2, "AVX2"}, {SimdPath::Simd128, "SIMD128"}};
inline const char* simdPathName(SimdPath path) { return nameIn(kSimdPaths, path); }
// Whether this build has `path` and this CPU runs it.
bool simdPathAvailable(SimdPath path);
// The fastest available path: what Terrain::buildTile uses unless told otherwise.
SimdPath bestSimdPath();

namespace classic_kernel {

// The widest lanes of all paths: a tile's rows are padded to a multiple of kColumnBlock columns,
// its vertices to a multiple of kVertexBlock.
inline constexpr int kColumnBlock = 4;
inline constexpr int kVertexBlock = 8;

// One octave's lattice axes along a row or column of grid points: latticeAxis(u) (noise.h) of
// u = (origin + k * step) * frequency for k < count, split into arrays. The cell is the whole
// number floor(u) as a double.
struct AxisArrays {
  double* cell;
  double* t;   // offset in [0, 1)
  double* w;   // fade(t)
  double* dw;  // fadeDerivative(t)
};

// The corner gradients (kGradX, kGradZ of the corner's hash) of one row of lattice cells: four
// doubles for corner index k at 4 k, the gradient (x, z) on the cell row's lower edge, then on its
// upper edge. A column whose cell's lower corners are at index k has its other corners at k + 1.
inline constexpr int kCornerGradient = 4;

// Doubles per column of one octave's column terms (Kernel::columnTerms): everything of
// gradientNoise (noise.h) that depends on the column alone while the rows stay in one row of
// lattice cells, computed as the scalar code computes it, laid out by the kernel for its lanes.
inline constexpr int kColumnTerms = 16;

// One row of one octave: its offset tz0 = t, tz1 = t - 1 in the cell, the fade and its derivative,
// and the octave's amplitude a and a * f (the gradient's scale).
struct RowTerms {
  double tz0, tz1, wz, dwz;
  double amplitude, amplitudeFrequency;
};

// classic's land colour (terrain_colour.h's terrainLandColour), as numbers.
struct ClassicColourTable {
  float grass[3], rock[3], snow[3];
  float rockFrom, rockTo, snowFrom, snowTo;
  float cliffSteepFrom, cliffSteepTo, cliffHeightFrom, cliffHeightTo;
};

// Per-vertex results of finish(): the height as float, the unit normal, and the colour's bytes
// packed r | g << 8 | b << 16 | 255 << 24.
struct VertexOut {
  float* height;
  float* nx;
  float* ny;
  float* nz;
  std::uint32_t* rgba;
};

struct Kernel {
  int columnLanes;  // doubles per lane: the counts below (but finish's) are multiples of it
  int vertexLanes;  // floats per lane: finish's count is a multiple of it
  // The lattice axes of `count` grid points (AxisArrays).
  void (*latticeAxes)(double origin, double step, double frequency, int count, const AxisArrays& out);
  // One octave's column terms of `count` columns (kColumnTerms doubles each, into terms) from
  // the corner gradients of the cell row, each column's corner index, and its axis t, w, dw.
  void (*columnTerms)(const double* cornerGradients, const std::int32_t* corner, const double* t, const double* w,
                      const double* dw, int count, double* terms);
  // One row of the height function for c < count: value[c] = offset + sum of a * noise over the
  // octaves in order, ddx[c] and ddz[c] the sums of (a f) * d/dx and (a f) * d/dz from 0, as Fbm::sample
  // adds them; octave i's column terms at terms[i], its row terms rows[i].
  void (*sumOctaves)(const double* const* terms, const RowTerms* rows, int octaves, double offset, int count,
                     double* value, double* ddx, double* ddz);
  // Height, normal and colour of `count` vertices from value and gradient.
  void (*finish)(const double* value, const double* ddx, const double* ddz, int count,
                 const ClassicColourTable& colours, const VertexOut& out);
};

// The kernel of `path`; the scalar one where this build or CPU lacks it (simdPathAvailable).
const Kernel& kernelFor(SimdPath path);

// Each path's kernel; the SIMD ones exist only in builds for their targets.
extern const Kernel kScalar;
extern const Kernel kSse2;
extern const Kernel kAvx2;
extern const Kernel kSimd128;

}  // namespace classic_kernel
}  // namespace sky
