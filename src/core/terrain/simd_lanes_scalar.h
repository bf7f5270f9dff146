// The lane type of one value per lane: the reference every SIMD path must equal bit for bit.
// The kernels (classic_kernel_lanes.h, continents_kernel_lanes.h) are written over it; each
// operation is the IEEE one per lane. Internal linkage: each file that includes it has its own copy.
#pragma once

#include <cmath>  // std::sqrt: correctly rounded; std::floor
#include <cstdint>

namespace sky {
namespace {

struct ScalarLanes {
  using D = double;
  using F = float;
  static constexpr bool kLatticeInLanes = false;  // the lattice lookup per point (Continents::lookUp)
  static constexpr int kDoubles = 1, kFloats = 1;
  static D load(const double* p) { return *p; }
  static void store(double* p, D v) { *p = v; }
  static void store(float* p, F v) { *p = v; }
  static D set(double x) { return x; }
  static F set(float x) { return x; }
  static D floor(D v) { return std::floor(v); }
  // The erosion kernel's (erosion_kernel_lanes.h): comparisons, a choice per lane, sqrt, and a
  // whole number's index.
  using Mask = bool;
  static Mask less(D a, D b) { return a < b; }
  static Mask equal(D a, D b) { return a == b; }
  static D select(Mask m, D ifTrue, D ifFalse) { return m ? ifTrue : ifFalse; }
  static D sqrt(D v) { return std::sqrt(v); }
  static D abs(D v) { return std::fabs(v); }
  static D max(D a, D b) { return a > b ? a : b; }
  static void indices(D v, std::int32_t* out) { *out = static_cast<std::int32_t>(v); }
  static void corners(const double* p, const std::int32_t* k, D& a, D& b, D& c, D& d) {
    const double* r = p + 4 * k[0];
    a = r[0];
    b = r[1];
    c = r[2];
    d = r[3];
  }
  static F floats(const double* p) { return static_cast<float>(*p); }
  static F negate(F v) { return -v; }
  static bool allAtMost(F v, float e) { return v <= e; }
  static bool allAtLeast(F v, float e) { return v >= e; }
  static F sqrt(F v) { return std::sqrt(v); }
  static F maxOf(F x, F lo) { return x < lo ? lo : x; }
  static F minOf(F x, F hi) { return hi < x ? hi : x; }
  static void storeRgba(std::uint32_t* p, F r, F g, F b) {
    *p = static_cast<std::uint32_t>(r) | static_cast<std::uint32_t>(g) << 8 | static_cast<std::uint32_t>(b) << 16 |
         0xff000000u;
  }
};

}  // namespace
}  // namespace sky
