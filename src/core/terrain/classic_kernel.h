// The classic preset's tile in SIMD lanes: the hot loop of Terrain::buildTile (height, analytic
// gradient, normal and colour per vertex), once per instruction set. Every path does the same
// IEEE operations in the same order per lane as the scalar one (no fused multiply-add, no
// approximate reciprocals, floor and hashes outside the lanes), so all give the same bits; the
// unit test test_simd_paths.cpp compares them on large grids, 1e8 m out too.
//
// The interface is plain pointers and numbers: a file compiled for AVX2 includes nothing else
// (no inline library code built for AVX2 that the linker could pick for a CPU without it).
#pragma once

#include <cstdint>

namespace sky {

// The instruction sets the classic kernel is written for. A build has those of its target
// (x86-64: scalar, SSE2 and AVX2, the last used only where the CPU has it; WebAssembly: scalar
// and SIMD128); other targets have the scalar path.
enum class SimdPath { Scalar, Sse2, Avx2, Simd128 };

const char* simdPathName(SimdPath path);
// Whether this build has `path` and this CPU runs it.
bool simdPathAvailable(SimdPath path);
// The fastest available path: what Terrain::buildTile uses unless told otherwise.
SimdPath bestSimdPath();

namespace classic_kernel {

// The widest lanes of all paths: a tile's rows are padded to a multiple of kColumnBlock columns,
// its vertices to a multiple of kVertexBlock.
inline constexpr int kColumnBlock = 4;
inline constexpr int kVertexBlock = 8;

// One octave's per-column terms while the rows stay in one lattice row of cells: everything of
// gradientNoise (noise.h) that depends on the column alone, as the scalar code computes it.
// Corner gradients (gx, gz) of the cell corners 00, 10, 01, 11; tx0 = t, tx1 = t - 1; wx, dwx:
// the fade and its derivative.
struct ColumnTerms {
  const double* nx00;  // gx00 * tx0
  const double* nx10;  // gx10 * tx1
  const double* nx01;  // gx01 * tx0
  const double* nx11;  // gx11 * tx1
  const double* gz00;
  const double* gz10;
  const double* gz01;
  const double* gz11;
  const double* wx;
  const double* dwx;
  const double* gxA;  // gx00 + (gx10 - gx00) * wx
  const double* gxB;  // gx01 - gx00
  const double* gxC;  // (gx00 - gx10 - gx01 + gx11) * wx
  const double* gzA;  // the same for gz
  const double* gzB;
  const double* gzC;
};
inline constexpr int kColumnTermArrays = 16;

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
  int columnLanes;  // doubles per lane: accumulateRow's count is a multiple of it
  int vertexLanes;  // floats per lane: finish's count is a multiple of it
  // value[c] += a * noise, ddx[c] += (a f) * d/dx, ddz[c] += (a f) * d/dz for c < count.
  void (*accumulateRow)(const ColumnTerms& columns, const RowTerms& row, int count, double* value, double* ddx,
                        double* ddz);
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
