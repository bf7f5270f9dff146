// Jets (value, gradient, Hessian) and the noise's second derivatives: the algebra against
// closed forms, and perlinNoiseJet against central differences of its own gradient.
#include <gtest/gtest.h>

#include "core/math/jet.h"
#include "core/math/noise.h"

namespace sky {
namespace {

// x and z as jets: the coordinates themselves.
Jet jetX(double x) { return {x, 1.0, 0.0, 0.0, 0.0, 0.0}; }
Jet jetZ(double z) { return {z, 0.0, 1.0, 0.0, 0.0, 0.0}; }

TEST(Jet, ProductsAndTheChainRuleCarryExactSecondDerivatives) {
  const double x = 1.5, z = -0.75;
  // f = x^2 z + 3z: gradient (2xz, x^2 + 3), Hessian (2z, 2x, 0).
  const Jet f = jetX(x) * jetX(x) * jetZ(z) + 3.0 * jetZ(z);
  EXPECT_DOUBLE_EQ(f.value, x * x * z + 3 * z);
  EXPECT_DOUBLE_EQ(f.ddx, 2 * x * z);
  EXPECT_DOUBLE_EQ(f.ddz, x * x + 3);
  EXPECT_DOUBLE_EQ(f.dxx, 2 * z);
  EXPECT_DOUBLE_EQ(f.dxz, 2 * x);
  EXPECT_DOUBLE_EQ(f.dzz, 0.0);
  // g = (x z)^2 through the chain rule (u^2: 2u, 2): Hessian (2 z^2, 4 x z, 2 x^2).
  const Jet u = jetX(x) * jetZ(z);
  const Jet g = chain(u, u.value * u.value, 2.0 * u.value, 2.0);
  EXPECT_DOUBLE_EQ(g.dxx, 2 * z * z);
  EXPECT_DOUBLE_EQ(g.dxz, 4 * x * z);
  EXPECT_DOUBLE_EQ(g.dzz, 2 * x * x);
  EXPECT_DOUBLE_EQ((f - f).value, 0.0);
}

TEST(PerlinJet, ValueAndGradientArePerlinNoiseBitForBit) {
  for (int i = 0; i < 500; ++i) {
    const double x = i * 0.377 - 90.0, z = i * -0.211 + 13.0;
    const NoiseSample s = perlinNoise(99, x, z);
    const Jet j = perlinNoiseJet(99, x, z);
    EXPECT_EQ(j.value, s.value);
    EXPECT_EQ(j.ddx, s.ddx);
    EXPECT_EQ(j.ddz, s.ddz);
  }
}

TEST(PerlinJet, HessianMatchesCentralDifferencesOfTheGradient) {
  const double e = 1e-6;
  EXPECT_NEAR(fadeSecondDerivative(0.3), (fadeDerivative(0.3 + e) - fadeDerivative(0.3 - e)) / (2 * e), 1e-7);
  EXPECT_EQ(fadeSecondDerivative(0.0), 0.0);
  EXPECT_EQ(fadeSecondDerivative(1.0), 0.0);
  for (int i = 0; i < 300; ++i) {
    const double x = -7.3 + i * 0.0731, z = 2.9 - i * 0.0443;
    const Jet j = perlinNoiseJet(11, x, z);
    const NoiseSample px = perlinNoise(11, x + e, z), mx = perlinNoise(11, x - e, z);
    const NoiseSample pz = perlinNoise(11, x, z + e), mz = perlinNoise(11, x, z - e);
    EXPECT_NEAR(j.dxx, (px.ddx - mx.ddx) / (2 * e), 1e-5) << x << "," << z;
    EXPECT_NEAR(j.dxz, (pz.ddx - mz.ddx) / (2 * e), 1e-5);
    EXPECT_NEAR(j.dxz, (px.ddz - mx.ddz) / (2 * e), 1e-5) << "symmetric";
    EXPECT_NEAR(j.dzz, (pz.ddz - mz.ddz) / (2 * e), 1e-5);
  }
}

}  // namespace
}  // namespace sky
