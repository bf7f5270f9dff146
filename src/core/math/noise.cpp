#include "core/math/noise.h"

#include <algorithm>

namespace sky {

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
