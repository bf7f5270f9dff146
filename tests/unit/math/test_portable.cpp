// The portable elementary functions (core/math/portable.h): close to the libm's (within a few
// units in the last place over the ranges the flight uses), exact where they must be, and the
// same bits on every target (a golden hash over thousands of results, kept the same natively and
// in WebAssembly).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/math/fnv.h"
#include "core/math/portable.h"

namespace sky {
namespace {

// Units in the last place between a and b (0 when equal).
double ulps(double a, double b) {
  if (a == b) return 0.0;
  const double scale = std::max(std::fabs(a), std::fabs(b));
  return std::fabs(a - b) / (std::nextafter(scale, std::numeric_limits<double>::infinity()) - scale);
}

// Arguments from -range to range, with odd ones among them (made with + * / alone: the same
// arguments on every target).
template <typename Check>
void overRange(double range, int n, Check check) {
  for (int i = 0; i <= n; ++i) check(-range + 2.0 * range * i / n + 1e-3 * ((i * 7919) % 1000) / 1000.0);
}

TEST(Portable, SinAndCosAreWithinAFewUlpsOfTheLibms) {
  double worst = 0.0;
  overRange(40.0, 20000, [&](double x) {
    // Near a zero the ulp is tiny: judge by the result's distance in ulps of 1 there.
    const double s = portable::sin(x), c = portable::cos(x);
    worst = std::max({worst, std::fabs(std::sin(x)) > 0.1 ? ulps(s, std::sin(x)) : std::fabs(s - std::sin(x)) / 2.2e-16,
                      std::fabs(std::cos(x)) > 0.1 ? ulps(c, std::cos(x)) : std::fabs(c - std::cos(x)) / 2.2e-16});
  });
  std::printf("sin, cos: worst %.2f ulp over [-40, 40]\n", worst);
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(portable::sin(0.0), 0.0);
  EXPECT_EQ(portable::cos(0.0), 1.0);
  EXPECT_NEAR(portable::sin(1e-9), 1e-9, 1e-25);
  EXPECT_NEAR(portable::sin(1e5), std::sin(1e5), 1e-10);  // far out, still reduced well
  EXPECT_TRUE(std::isnan(portable::sin(std::numeric_limits<double>::infinity())));
}

TEST(Portable, ExpIsWithinAFewUlpsOfTheLibmsAndExactAtZero) {
  double worst = 0.0;
  overRange(700.0, 20000, [&](double x) { worst = std::max(worst, ulps(portable::exp(x), std::exp(x))); });
  overRange(2.0, 20000, [&](double x) { worst = std::max(worst, ulps(portable::exp(x), std::exp(x))); });
  std::printf("exp: worst %.2f ulp over [-700, 700]\n", worst);
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(portable::exp(0.0), 1.0);
  EXPECT_EQ(portable::exp(-800.0), 0.0);
  EXPECT_EQ(portable::exp(800.0), std::numeric_limits<double>::infinity());
}

TEST(Portable, Atan2AndAsinAreWithinAFewUlpsOfTheLibmsInEveryQuadrant) {
  double worst = 0.0;
  for (int i = 0; i < 400; ++i) {
    for (int j = 0; j < 50; ++j) {
      const double angle = -3.14 + 6.28 * i / 399.0, radius = 1e-3 + j * 37.0;
      const double y = radius * std::sin(angle), x = radius * std::cos(angle);
      worst = std::max(worst, ulps(portable::atan2(y, x), std::atan2(y, x)));
    }
  }
  overRange(1.0, 20000, [&](double x) { worst = std::max(worst, ulps(portable::asin(x), std::asin(x))); });
  std::printf("atan2, asin: worst %.2f ulp\n", worst);
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(portable::atan2(0.0, 1.0), 0.0);
  EXPECT_EQ(portable::atan2(0.0, -1.0), std::atan2(0.0, -1.0));
  EXPECT_EQ(portable::atan2(1.0, 0.0), std::atan2(1.0, 0.0));
  EXPECT_EQ(portable::asin(2.0), std::asin(1.0));  // clamped
}

TEST(Portable, AngleAxisTurnsAsGlmsDoes) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, -1.0, 0.5));
  for (const double angle : {-2.5, -0.01, 0.0, 0.7, 3.0}) {
    const glm::dquat p = portable::angleAxis(angle, axis), q = glm::angleAxis(angle, axis);
    EXPECT_NEAR(p.w, q.w, 1e-15);
    EXPECT_NEAR(p.x, q.x, 1e-15);
    EXPECT_NEAR(p.y, q.y, 1e-15);
    EXPECT_NEAR(p.z, q.z, 1e-15);
  }
}

// The point of them: the same bits natively and in WebAssembly. The hash below was taken
// natively; the WebAssembly build of this suite must give it too.
TEST(Portable, GoldenHashIsIdenticalOnEveryTarget) {
  std::uint64_t h = kFnvStart;
  const auto add = [&h](double v) { h = fnv(h, &v, sizeof v); };
  overRange(50.0, 4000, [&](double x) {
    add(portable::sin(x));
    add(portable::cos(x));
    add(portable::exp(x * 10.0));
    add(portable::atan(x));
    add(portable::atan2(x, 1.5 - x));
    add(portable::asin(x / 50.0));
  });
  std::printf("portable: hash %016llx\n", static_cast<unsigned long long>(h));
  EXPECT_EQ(h, 0x96ba348aa45d437bull);
}

}  // namespace
}  // namespace sky
