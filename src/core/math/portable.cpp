#include "core/math/portable.h"

#include <cmath>
#include <cstddef>
#include <limits>

namespace sky::portable {

namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kHalfPi = 1.5707963267948966;
constexpr double kTwoOverPi = 0.6366197723675814;
// pi/2 in three parts (Cody and Waite): the first two of 33 significant bits, so that n times
// each is exact for |n| < 2^20, the third the rest rounded.
constexpr double kHalfPi1 = 1.5707963267341256;
constexpr double kHalfPi2 = 6.077100506303966e-11;
constexpr double kHalfPi3 = 2.0222662487959506e-21;
// ln 2 in two parts: the first of 32 significant bits (k times it exact for |k| < 2^21).
constexpr double kLn2Hi = 0.6931471806019545;
constexpr double kLn2Lo = -4.2009150726810846e-11;

// c[0] z^(N-1) + c[1] z^(N-2) + ... + c[N-1], by Horner's rule (a multiply, then an add, each
// rounded: the same bits everywhere).
template <std::size_t N>
double horner(double z, const double (&c)[N]) {
  double p = c[0];
  for (std::size_t i = 1; i < N; ++i) p = p * z + c[i];
  return p;
}

// The Taylor series on |r| <= pi/4, to the term whose size is far under an ulp there.
double sinKernel(double r) {
  static constexpr double kTerms[] = {-1.0 / 51090942171709440000.0, 1.0 / 121645100408832000.0,  // -1/21!, 1/19!
                                      -1.0 / 355687428096000.0,      1.0 / 1307674368000.0,     -1.0 / 6227020800.0,
                                      1.0 / 39916800.0,              -1.0 / 362880.0,            1.0 / 5040.0,
                                      -1.0 / 120.0,                  1.0 / 6.0};  // ... 1/3!
  const double z = r * r;
  return r - r * z * horner(z, kTerms);
}

double cosKernel(double r) {
  static constexpr double kTerms[] = {1.0 / 1124000727777607680000.0, -1.0 / 2432902008176640000.0,  // 1/22!, -1/20!
                                      1.0 / 6402373705728000.0,       -1.0 / 20922789888000.0,    1.0 / 87178291200.0,
                                      -1.0 / 479001600.0,             1.0 / 3628800.0,            -1.0 / 40320.0,
                                      1.0 / 720.0,                    -1.0 / 24.0};  // ... 1/4!
  const double z = r * r;
  return 1.0 - z * (0.5 + z * horner(z, kTerms));
}

// x = n pi/2 + r with |r| <= pi/4 (a little more for large |x|); the quadrant n mod 4.
double reduce(double x, int& quadrant) {
  const double n = std::floor(x * kTwoOverPi + 0.5);
  quadrant = static_cast<int>(n - 4.0 * std::floor(n * 0.25));
  return ((x - n * kHalfPi1) - n * kHalfPi2) - n * kHalfPi3;
}

// atan(k/8) for k = 1..8, each as the double nearest and the rest.
constexpr double kAtanEighths[8][2] = {
    {0.12435499454676144, -3.1253241424539383e-18}, {0.24497866312686414, 1.0698755618734451e-17},
    {0.35877067027057225, -2.4623815582638635e-17}, {0.4636476090008061, 2.2698777452961687e-17},
    {0.5585993153435624, -5.4556305485916264e-18}, {0.6435011087932844, 1.5834785051444286e-17},
    {0.7188299996216245, -2.1478388444456983e-17}, {0.7853981633974483, 3.061616997868383e-17}};
constexpr double kHalfPiLo = 6.123233995736766e-17;  // pi/2 - kHalfPi

// atan on |u| <= 1/16 by its series, to the term far under an ulp there.
double atanSeries(double u) {
  static constexpr double kTerms[] = {1.0 / 15.0, -1.0 / 13.0, 1.0 / 11.0, -1.0 / 9.0, 1.0 / 7.0, -1.0 / 5.0, 1.0 / 3.0};
  const double z = u * u;
  return u - u * z * horner(z, kTerms);
}

// atan on [0, 1]: atan(c) + atan((t - c) / (1 + t c)) with c the nearest eighth, so that the
// series' argument is at most 1/16.
double atanUnit(double t) {
  const int k = static_cast<int>(std::floor(t * 8.0 + 0.5));
  if (k == 0) return atanSeries(t);
  const double c = k / 8.0;
  return kAtanEighths[k - 1][0] + (kAtanEighths[k - 1][1] + atanSeries((t - c) / (1.0 + t * c)));
}

}  // namespace

double sin(double x) {
  if (!std::isfinite(x)) return std::numeric_limits<double>::quiet_NaN();
  int quadrant = 0;
  const double r = reduce(x, quadrant);
  switch (quadrant) {
    case 0: return sinKernel(r);
    case 1: return cosKernel(r);
    case 2: return -sinKernel(r);
    default: return -cosKernel(r);
  }
}

double cos(double x) {
  if (!std::isfinite(x)) return std::numeric_limits<double>::quiet_NaN();
  int quadrant = 0;
  const double r = reduce(x, quadrant);
  switch (quadrant) {
    case 0: return cosKernel(r);
    case 1: return -sinKernel(r);
    case 2: return -cosKernel(r);
    default: return sinKernel(r);
  }
}

double exp(double x) {
  if (std::isnan(x)) return x;
  if (x > 709.782712893384) return std::numeric_limits<double>::infinity();
  if (x < -745.2) return 0.0;
  // x = k ln 2 + r, |r| <= ln 2 / 2; e^r by its series to r^14 / 14!.
  const double k = std::floor(x / 0.6931471805599453 + 0.5);
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  static constexpr double kTerms[] = {1.0 / 87178291200.0, 1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0,  // 1/14! ...
                                      1.0 / 3628800.0,     1.0 / 362880.0,     1.0 / 40320.0,     1.0 / 5040.0,
                                      1.0 / 720.0,         1.0 / 120.0,        1.0 / 24.0,        1.0 / 6.0,
                                      0.5};  // ... 1/2!
  const double p = 1.0 + r + r * r * horner(r, kTerms);
  return std::ldexp(p, static_cast<int>(k));  // exact: a change of the exponent
}

double atan(double x) {
  if (std::isnan(x)) return x;
  const double a = std::fabs(x);
  const double angle = a <= 1.0 ? atanUnit(a) : kHalfPi + (kHalfPiLo - atanUnit(1.0 / a));
  return x < 0.0 ? -angle : angle;
}

double atan2(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return std::numeric_limits<double>::quiet_NaN();
  if (y == 0.0) return std::signbit(x) ? std::copysign(kPi, y) : y;  // +-0 or +-pi, as libm's
  if (std::fabs(x) >= std::fabs(y)) {
    const double a = atan(y / x);
    if (x > 0.0) return a;
    return y > 0.0 ? kPi + (2.0 * kHalfPiLo + a) : -kPi + (a - 2.0 * kHalfPiLo);
  }
  return y > 0.0 ? kHalfPi + (kHalfPiLo - atan(x / y)) : -kHalfPi - (kHalfPiLo + atan(x / y));
}

double asin(double x) {
  if (std::isnan(x)) return x;
  const double c = x < -1.0 ? -1.0 : (x > 1.0 ? 1.0 : x);
  return atan2(c, std::sqrt((1.0 - c) * (1.0 + c)));
}

glm::dquat angleAxis(double angle, const glm::dvec3& axis) {
  const double s = sin(angle * 0.5);
  return glm::dquat(cos(angle * 0.5), axis.x * s, axis.y * s, axis.z * s);
}

}  // namespace sky::portable
