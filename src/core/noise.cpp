#include "core/noise.h"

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

namespace {

// The 8 gradient directions: axes and diagonals (unnormalised, as in improved Perlin noise).
constexpr double kGradX[8] = {1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 0.0, 0.0};
constexpr double kGradZ[8] = {1.0, 1.0, -1.0, -1.0, 0.0, 0.0, 1.0, -1.0};

}  // namespace

NoiseSample gradientNoise(const LatticeAxis& ax, const LatticeAxis& az, std::uint32_t h00,
                          std::uint32_t h10, std::uint32_t h01, std::uint32_t h11) {
  const double tx0 = ax.t, tx1 = ax.t - 1.0;
  const double tz0 = az.t, tz1 = az.t - 1.0;
  const std::uint32_t g00 = h00 & 7u, g10 = h10 & 7u, g01 = h01 & 7u, g11 = h11 & 7u;
  // Corner contributions: dot(gradient, offset from corner).
  const double n00 = kGradX[g00] * tx0 + kGradZ[g00] * tz0;
  const double n10 = kGradX[g10] * tx1 + kGradZ[g10] * tz0;
  const double n01 = kGradX[g01] * tx0 + kGradZ[g01] * tz1;
  const double n11 = kGradX[g11] * tx1 + kGradZ[g11] * tz1;
  // Bilinear blend with fade weights: n = a + b*wx + c*wz + d*wx*wz.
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

NoiseSample PerlinNoise::sample(double x, double z) const {
  const LatticeAxis ax = latticeAxis(x);
  const LatticeAxis az = latticeAxis(z);
  return gradientNoise(ax, az, latticeHash(seed_, ax.cell, az.cell),
                       latticeHash(seed_, ax.cell + 1, az.cell),
                       latticeHash(seed_, ax.cell, az.cell + 1),
                       latticeHash(seed_, ax.cell + 1, az.cell + 1));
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
    const LatticeAxis ax = latticeAxis(x * f);
    const LatticeAxis az = latticeAxis(z * f);
    const std::uint32_t s = octaveSeeds_[i];
    const NoiseSample n =
        gradientNoise(ax, az, latticeHash(s, ax.cell, az.cell), latticeHash(s, ax.cell + 1, az.cell),
                      latticeHash(s, ax.cell, az.cell + 1), latticeHash(s, ax.cell + 1, az.cell + 1));
    sum.value += a * n.value;
    sum.ddx += a * f * n.ddx;
    sum.ddz += a * f * n.ddz;
  }
  return sum;
}

}  // namespace sky
