// Seeded 2D gradient (Perlin) noise with the quintic fade, its analytic gradient, and FBM.
//
// Contract: pure functions of (seed, x, z) in double precision. No libm calls, no fused
// multiply-add (the build pins -ffp-contract=off), one fixed evaluation order: the same seed
// gives bit-identical results natively and in WebAssembly. Lattice cells are hashed from the
// low 32 bits of their integer coordinates: the finest octave first repeats 8.6e10 m out
// (start positions are limited to 1e10 m).
#pragma once

#include <cmath>  // std::floor: exact on every IEEE target
#include <cstdint>

#include "core/math/jet.h"

namespace sky {

// Quintic fade 6t^5 - 15t^4 + 10t^3 and its derivatives 30t^4 - 60t^3 + 30t^2 and
// 120t^3 - 180t^2 + 60t (zero at both ends too: the fade is C2 where it meets 0 and 1).
constexpr double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
constexpr double fadeDerivative(double t) { return 30.0 * t * t * (t * (t - 2.0) + 1.0); }
constexpr double fadeSecondDerivative(double t) { return 60.0 * t * (t * (2.0 * t - 3.0) + 1.0); }

// A noise value with its partial derivatives d/dx and d/dz.
struct NoiseSample {
  double value = 0.0;
  double ddx = 0.0;
  double ddz = 0.0;
};

// One axis of a lattice lookup: integer cell, offset inside it, and the fade weights.
// Splitting the evaluation per axis lets a regular grid precompute a row or column once.
struct LatticeAxis {
  std::int64_t cell;
  double t;      // offset in [0, 1)
  double w;      // fade(t)
  double dw;     // fadeDerivative(t)
};

inline LatticeAxis latticeAxis(double u) {
  const double cell = std::floor(u);
  const double t = u - cell;
  return {static_cast<std::int64_t>(cell), t, fade(t), fadeDerivative(t)};
}

// Hash of a lattice corner; the gradient is one of 8 directions chosen by its low bits.
inline std::uint32_t latticeHash(std::uint32_t seed, std::int64_t ix, std::int64_t iz) {
  // Integer mixing (in the style of lowbias32): wraps at 2^32 cells, far beyond any flight.
  std::uint32_t h = static_cast<std::uint32_t>(ix) * 0x8da6b343u;
  h ^= static_cast<std::uint32_t>(iz) * 0xd8163841u;
  h ^= seed * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

// The 8 gradient directions: axes and diagonals (unnormalised, as in improved Perlin noise).
inline constexpr double kGradX[8] = {1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 0.0, 0.0};
inline constexpr double kGradZ[8] = {1.0, 1.0, -1.0, -1.0, 0.0, 0.0, 1.0, -1.0};

// Gradient noise from precomputed axes and the four corner hashes (h00 at (ix, iz),
// h10 at (ix+1, iz), h01 at (ix, iz+1), h11 at (ix+1, iz+1)). Range about [-1, 1].
// Inline: it is the inner loop of every tile.
inline NoiseSample gradientNoise(const LatticeAxis& ax, const LatticeAxis& az, std::uint32_t h00,
                                 std::uint32_t h10, std::uint32_t h01, std::uint32_t h11) {
  const double tx0 = ax.t, tx1 = ax.t - 1.0;
  const double tz0 = az.t, tz1 = az.t - 1.0;
  const std::uint32_t g00 = h00 & 7u, g10 = h10 & 7u, g01 = h01 & 7u, g11 = h11 & 7u;
  // Corner contributions: dot(gradient, offset from corner).
  const double n00 = kGradX[g00] * tx0 + kGradZ[g00] * tz0;
  const double n10 = kGradX[g10] * tx1 + kGradZ[g10] * tz0;
  const double n01 = kGradX[g01] * tx0 + kGradZ[g01] * tz1;
  const double n11 = kGradX[g11] * tx1 + kGradZ[g11] * tz1;
  // Bilinear blend with fade weights: n = n00 + b*wx + c*wz + d*wx*wz.
  const double b = n10 - n00;
  const double c = n01 - n00;
  const double d = n00 - n10 - n01 + n11;
  NoiseSample s;
  s.value = n00 + b * ax.w + c * az.w + d * ax.w * az.w;
  // Analytic gradient: the blended corner gradients plus the fade terms.
  const double gx = kGradX[g00] + (kGradX[g10] - kGradX[g00]) * ax.w +
                    (kGradX[g01] - kGradX[g00]) * az.w +
                    (kGradX[g00] - kGradX[g10] - kGradX[g01] + kGradX[g11]) * ax.w * az.w;
  const double gz = kGradZ[g00] + (kGradZ[g10] - kGradZ[g00]) * ax.w +
                    (kGradZ[g01] - kGradZ[g00]) * az.w +
                    (kGradZ[g00] - kGradZ[g10] - kGradZ[g01] + kGradZ[g11]) * ax.w * az.w;
  s.ddx = gx + (b + d * az.w) * ax.dw;
  s.ddz = gz + (c + d * ax.w) * az.dw;
  return s;
}

// One octave of seeded gradient noise at (x, z) in lattice units: what Fbm sums per octave.
inline NoiseSample perlinNoise(std::uint32_t seed, double x, double z) {
  const LatticeAxis ax = latticeAxis(x);
  const LatticeAxis az = latticeAxis(z);
  return gradientNoise(ax, az, latticeHash(seed, ax.cell, az.cell), latticeHash(seed, ax.cell + 1, az.cell),
                       latticeHash(seed, ax.cell, az.cell + 1), latticeHash(seed, ax.cell + 1, az.cell + 1));
}

// The same octave with its second derivatives, in lattice units: value and gradient equal
// perlinNoise's bit for bit (the same operations in the same order). For height functions whose
// later layers depend on the slope of earlier ones (core/terrain/continents.h).
inline Jet perlinNoiseJet(std::uint32_t seed, double x, double z) {
  const LatticeAxis ax = latticeAxis(x);
  const LatticeAxis az = latticeAxis(z);
  const std::uint32_t g00 = latticeHash(seed, ax.cell, az.cell) & 7u, g10 = latticeHash(seed, ax.cell + 1, az.cell) & 7u;
  const std::uint32_t g01 = latticeHash(seed, ax.cell, az.cell + 1) & 7u, g11 = latticeHash(seed, ax.cell + 1, az.cell + 1) & 7u;
  const double tx0 = ax.t, tx1 = ax.t - 1.0;
  const double tz0 = az.t, tz1 = az.t - 1.0;
  const double n00 = kGradX[g00] * tx0 + kGradZ[g00] * tz0;
  const double n10 = kGradX[g10] * tx1 + kGradZ[g10] * tz0;
  const double n01 = kGradX[g01] * tx0 + kGradZ[g01] * tz1;
  const double n11 = kGradX[g11] * tx1 + kGradZ[g11] * tz1;
  const double b = n10 - n00;
  const double c = n01 - n00;
  const double d = n00 - n10 - n01 + n11;
  // b, c and d are linear in the offsets, with gradients (bx, bz), (cx, cz), (dx, dz): only the
  // fade weights curve.
  const double bx = kGradX[g10] - kGradX[g00], bz = kGradZ[g10] - kGradZ[g00];
  const double cx = kGradX[g01] - kGradX[g00], cz = kGradZ[g01] - kGradZ[g00];
  const double dx = kGradX[g00] - kGradX[g10] - kGradX[g01] + kGradX[g11];
  const double dz = kGradZ[g00] - kGradZ[g10] - kGradZ[g01] + kGradZ[g11];
  const double gx = kGradX[g00] + bx * ax.w + cx * az.w + dx * ax.w * az.w;
  const double gz = kGradZ[g00] + bz * ax.w + cz * az.w + dz * ax.w * az.w;
  const double ddwx = fadeSecondDerivative(ax.t), ddwz = fadeSecondDerivative(az.t);
  Jet j;
  j.value = n00 + b * ax.w + c * az.w + d * ax.w * az.w;
  j.ddx = gx + (b + d * az.w) * ax.dw;
  j.ddz = gz + (c + d * ax.w) * az.dw;
  j.dxx = 2.0 * (bx + dx * az.w) * ax.dw + (b + d * az.w) * ddwx;
  j.dzz = 2.0 * (cz + dz * ax.w) * az.dw + (c + d * ax.w) * ddwz;
  j.dxz = (bz + dz * az.w) * ax.dw + (cx + dx * ax.w) * az.dw + d * ax.dw * az.dw;
  return j;
}

// height(x, z) = offset + sum_{i<octaves} amplitude * persistence^i * noise_i(frequency * lacunarity^i * (x, z))
// Each octave hashes with its own seed so octaves are uncorrelated.
struct FbmParams {
  int octaves = 6;
  double persistence = 0.5;
  double lacunarity = 2.0;
  double frequency = 1.0 / 640.0;  // cycles per metre of the first octave
  double amplitude = 150.0;        // metres of the first octave
  double offset = 12.0;            // metres: lifts the world so land outweighs sea
};

// Seed of octave i for a world seed (shared by every evaluation path).
std::uint32_t octaveSeed(std::uint32_t worldSeed, int octave);

// FBM of seeded Perlin noise: height in metres with its analytic gradient.
class Fbm {
 public:
  Fbm(std::uint32_t seed, const FbmParams& params);
  const FbmParams& params() const { return params_; }
  std::uint32_t seed() const { return seed_; }
  NoiseSample sample(double x, double z) const;
  double height(double x, double z) const { return sample(x, z).value; }

  // Per-octave frequency, amplitude and seed, computed once (powers by repeated multiplication).
  double octaveFrequency(int i) const { return frequencies_[i]; }
  double octaveAmplitude(int i) const { return amplitudes_[i]; }
  std::uint32_t octaveSeed(int i) const { return octaveSeeds_[i]; }

  static constexpr int kMaxOctaves = 12;

 private:
  std::uint32_t seed_;
  FbmParams params_;
  std::uint32_t octaveSeeds_[kMaxOctaves];
  double frequencies_[kMaxOctaves];
  double amplitudes_[kMaxOctaves];
};

}  // namespace sky
