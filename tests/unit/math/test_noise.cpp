// Noise: fade curve, range, continuity, analytic gradient, FBM against a direct sum, seeds,
// bit-identical determinism (golden hash shared by the native and WebAssembly runs).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/math/noise.h"
#include "support/reference_terrain.h"

namespace sky {
namespace {

TEST(Fade, QuinticEndpointsAndShape) {
  EXPECT_EQ(fade(0.0), 0.0);
  EXPECT_EQ(fade(1.0), 1.0);
  EXPECT_DOUBLE_EQ(fade(0.5), 0.5);
  for (double t = 0.0; t <= 1.0; t += 0.125) {
    const double expected = 6 * std::pow(t, 5) - 15 * std::pow(t, 4) + 10 * std::pow(t, 3);
    EXPECT_NEAR(fade(t), expected, 1e-15) << t;
  }
  // Zero first derivative at the lattice points (no creases), matching the analytic form.
  EXPECT_EQ(fadeDerivative(0.0), 0.0);
  EXPECT_EQ(fadeDerivative(1.0), 0.0);
  EXPECT_NEAR(fadeDerivative(0.3), (fade(0.3 + 1e-6) - fade(0.3 - 1e-6)) / 2e-6, 1e-8);
}

TEST(Perlin, ZeroAtLatticePointsAndBoundedRange) {
  const auto noise = [](double x, double z) { return perlinNoise(7, x, z).value; };
  EXPECT_EQ(noise(3.0, -5.0), 0.0);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 20000; ++i) {
    const double v = noise(i * 0.1373, i * 0.0917 - 400.0);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_GE(lo, -1.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_LT(lo, -0.4);  // it does vary
  EXPECT_GT(hi, 0.4);
}

TEST(Perlin, ContinuousAcrossCellBorders) {
  const auto noise = [](double x, double z) { return perlinNoise(3, x, z).value; };
  for (double x = -3.0; x <= 3.0; x += 1.0) {
    const double a = noise(x - 1e-9, 0.37), b = noise(x + 1e-9, 0.37);
    EXPECT_NEAR(a, b, 1e-8) << x;
  }
}

TEST(Perlin, AnalyticGradientMatchesFiniteDifferences) {
  const auto noise = [](double x, double z) { return perlinNoise(11, x, z).value; };
  const double e = 1e-6;
  for (int i = 0; i < 200; ++i) {
    const double x = -7.3 + i * 0.0731, z = 2.9 - i * 0.0443;
    const NoiseSample s = perlinNoise(11, x, z);
    EXPECT_NEAR(s.ddx, (noise(x + e, z) - noise(x - e, z)) / (2 * e), 1e-6);
    EXPECT_NEAR(s.ddz, (noise(x, z + e) - noise(x, z - e)) / (2 * e), 1e-6);
  }
}

TEST(Perlin, MatchesTheReferenceImplementation) {
  const auto noise = [](double x, double z) { return perlinNoise(99, x, z).value; };
  for (int i = 0; i < 500; ++i) {
    const double x = i * 0.377 - 90.0, z = i * -0.211 + 13.0;
    EXPECT_NEAR(noise(x, z), reference::perlin<double>(99, x, z), 1e-12);
  }
}

TEST(Fbm, EqualsTheDirectSum) {
  const FbmParams p;  // 6 octaves, persistence 0.5, lacunarity 2
  ASSERT_EQ(p.octaves, 6);
  ASSERT_EQ(p.persistence, 0.5);
  ASSERT_EQ(p.lacunarity, 2.0);
  const Fbm fbm(5, p);
  for (int i = 0; i < 300; ++i) {
    const double x = i * 13.7 - 2000.0, z = i * -7.9 + 450.0;
    double sum = p.offset;
    for (int o = 0; o < 6; ++o) {
      const double f = p.frequency * std::pow(2.0, o), a = p.amplitude * std::pow(0.5, o);
      sum += a * perlinNoise(octaveSeed(5, o), f * x, f * z).value;
    }
    EXPECT_NEAR(fbm.height(x, z), sum, 1e-9);
  }
}

TEST(Fbm, GradientMatchesFiniteDifferences) {
  const Fbm fbm(5, FbmParams{});
  const double e = 1e-4;
  for (int i = 0; i < 100; ++i) {
    const double x = i * 31.3 - 1500.0, z = i * 17.1 - 800.0;
    const NoiseSample s = fbm.sample(x, z);
    EXPECT_NEAR(s.ddx, (fbm.height(x + e, z) - fbm.height(x - e, z)) / (2 * e), 1e-5);
    EXPECT_NEAR(s.ddz, (fbm.height(x, z + e) - fbm.height(x, z - e)) / (2 * e), 1e-5);
  }
}

TEST(Fbm, SeedChangesTheWorldAndSameSeedRepeats) {
  const Fbm a(1, FbmParams{}), b(1, FbmParams{}), c(2, FbmParams{});
  int different = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = i * 97.0, z = i * -53.0;
    EXPECT_EQ(a.height(x, z), b.height(x, z));
    different += a.height(x, z) != c.height(x, z);
  }
  EXPECT_GT(different, 95);
}

// FNV-1a over the exact bits of a fixed grid of heights and gradients.
std::uint64_t hashGrid(std::uint32_t seed) {
  const Fbm fbm(seed, FbmParams{});
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    for (int i = 0; i < 8; ++i) {
      h ^= (bits >> (8 * i)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  for (int j = -32; j < 32; ++j) {
    for (int i = -32; i < 32; ++i) {
      const NoiseSample s = fbm.sample(i * 37.25 + 0.125, j * 41.5 - 0.375);
      mix(s.value);
      mix(s.ddx);
      mix(s.ddz);
    }
  }
  return h;
}

TEST(Determinism, GoldenHashIsIdenticalOnEveryTarget) {
  // Computed once and committed: a native run and the WebAssembly run under Node must both
  // reproduce it bit for bit. If the generator changes on purpose, update the value.
  EXPECT_EQ(hashGrid(42), 0x9d26cba45ad6a372ull) << std::hex << "got 0x" << hashGrid(42);
}

}  // namespace
}  // namespace sky
