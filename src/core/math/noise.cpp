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
