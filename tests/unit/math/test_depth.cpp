// Depth precision: with the near plane at 1 m, surfaces 0.5 m apart far away collapse onto one
// 24-bit value under the perspective depth but stay apart under the shaders' logarithmic depth.
#include <gtest/gtest.h>

#include "core/math/depth.h"

namespace sky {
namespace {

constexpr double kNear = 1.0, kFar = 40000.0;  // metres: farther than any view distance

TEST(Depth, LogarithmicDepthSpansZeroToOne) {
  EXPECT_NEAR(logDepth(0.0, kFar), 0.0, 1e-12);
  EXPECT_NEAR(logDepth(kFar, kFar), 1.0, 1e-12);
  EXPECT_NEAR(perspectiveDepth(kNear, kNear, kFar), 0.0, 1e-12);
  EXPECT_NEAR(perspectiveDepth(kFar, kNear, kFar), 1.0, 1e-12);
  double previous = -1.0;
  for (double d = 1.0; d <= kFar; d *= 1.5) {  // monotonic: nearer always wins the depth test
    EXPECT_GT(logDepth(d, kFar), previous);
    previous = logDepth(d, kFar);
  }
}

TEST(Depth, HalfAMetreApartStaysApartFarAway) {
  for (const double d : {5000.0, 20000.0}) {
    EXPECT_EQ(depthBits24(perspectiveDepth(d, kNear, kFar)), depthBits24(perspectiveDepth(d + 0.5, kNear, kFar)))
        << "the perspective depth was expected to collapse at " << d << " m";
    EXPECT_LT(depthBits24(logDepth(d, kFar)) + 10, depthBits24(logDepth(d + 0.5, kFar))) << d << " m";
  }
  // Near the camera too: 1 cm apart at 1 m (the plane's own faces in the cockpit view).
  EXPECT_LT(depthBits24(logDepth(1.0, kFar)), depthBits24(logDepth(1.01, kFar)));
}

}  // namespace
}  // namespace sky
