#include "core/math/noise.h"

#include <algorithm>
#include <cmath>  // std::floor: exact on every IEEE target

namespace sky {

LatticeAxis latticeAxis(double u) {
  const double cell = std::floor(u);
  const double t = u - cell;
  return {static_cast<std::int64_t>(cell), t, fade(t), fadeDerivative(t)};
}

std::uint32_t latticeHash(std::uint32_t seed, std::int64_t ix, std::int64_t iz) {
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

Jet perlinNoiseJet(std::uint32_t seed, double x, double z) {
  const LatticeAxis ax = latticeAxis(x);
  const LatticeAxis az = latticeAxis(z);
  const std::uint32_t g00 = latticeHash(seed, ax.cell, az.cell) & 7u, g10 = latticeHash(seed, ax.cell + 1, az.cell) & 7u;
  const std::uint32_t g01 = latticeHash(seed, ax.cell, az.cell + 1) & 7u, g11 = latticeHash(seed, ax.cell + 1, az.cell + 1) & 7u;
  const NoiseSample s = gradientNoise(ax, az, g00, g10, g01, g11);
  // n = n00 + b*wx + c*wz + d*wx*wz as in gradientNoise, where the corner terms (so b, c, d) are
  // linear in the offsets: only the fade weights curve. (bx, bz) is b's gradient, and so on.
  const double tx0 = ax.t, tx1 = ax.t - 1.0;
  const double tz0 = az.t, tz1 = az.t - 1.0;
  const double n00 = kGradX[g00] * tx0 + kGradZ[g00] * tz0;
  const double n10 = kGradX[g10] * tx1 + kGradZ[g10] * tz0;
  const double n01 = kGradX[g01] * tx0 + kGradZ[g01] * tz1;
  const double n11 = kGradX[g11] * tx1 + kGradZ[g11] * tz1;
  const double b = n10 - n00, c = n01 - n00, d = n00 - n10 - n01 + n11;
  const double bx = kGradX[g10] - kGradX[g00], bz = kGradZ[g10] - kGradZ[g00];
  const double cx = kGradX[g01] - kGradX[g00];
  const double cz = kGradZ[g01] - kGradZ[g00];
  const double dx = kGradX[g00] - kGradX[g10] - kGradX[g01] + kGradX[g11];
  const double dz = kGradZ[g00] - kGradZ[g10] - kGradZ[g01] + kGradZ[g11];
  const double ddwx = fadeSecondDerivative(ax.t), ddwz = fadeSecondDerivative(az.t);
  Jet j;
  j.value = s.value;
  j.ddx = s.ddx;
  j.ddz = s.ddz;
  j.dxx = 2.0 * (bx + dx * az.w) * ax.dw + (b + d * az.w) * ddwx;
  j.dzz = 2.0 * (cz + dz * ax.w) * az.dw + (c + d * ax.w) * ddwz;
  j.dxz = (bz + dz * az.w) * ax.dw + (cx + dx * ax.w) * az.dw + d * ax.dw * az.dw;
  return j;
}

std::uint32_t octaveSeed(std::uint32_t worldSeed, int octave) {
  return latticeHash(worldSeed, octave, 0x5eed) ^ (0x9e3779b9u * static_cast<std::uint32_t>(octave + 1));
}

Fbm::Fbm(std::uint32_t seed, const FbmParams& params) : seed_(seed), params_(params) {
  params_.octaves = std::clamp(params_.octaves, 1, kMaxOctaves);
  double f = params_.frequency, a = params_.amplitude;
  for (int i = 0; i < params_.octaves; ++i) {
    octaveSeeds_[i] = sky::octaveSeed(seed, i);
    frequencies_[i] = f;
    amplitudes_[i] = a;
    f *= params_.lacunarity;
    a *= params_.persistence;
  }
}

NoiseSample Fbm::sample(double x, double z) const {
  NoiseSample sum;
  sum.value = params_.offset;
  for (int i = 0; i < params_.octaves; ++i) {
    const double f = frequencies_[i], a = amplitudes_[i];
    const NoiseSample n = perlinNoise(octaveSeeds_[i], x * f, z * f);
    sum.value += a * n.value;
    sum.ddx += a * f * n.ddx;
    sum.ddz += a * f * n.ddz;
  }
  return sum;
}

}  // namespace sky
