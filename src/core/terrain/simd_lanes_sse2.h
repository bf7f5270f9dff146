// The lane type of SSE2 (every x86-64 CPU): 2 doubles, 4 floats per lane.
// The kernels (classic_kernel_lanes.h, continents_kernel_lanes.h) are written over it; each
// operation is the IEEE one per lane. Internal linkage: each file that includes it has its own copy.
#pragma once

#include <emmintrin.h>
#include <cmath>  // std::floor (SSE2 has no rounding instruction; this file is built for the baseline)
#include <cstdint>

namespace sky {
namespace {

struct D2 {
  __m128d v;
};
inline D2 operator+(D2 a, D2 b) { return {_mm_add_pd(a.v, b.v)}; }
inline D2 operator-(D2 a, D2 b) { return {_mm_sub_pd(a.v, b.v)}; }
inline D2 operator*(D2 a, D2 b) { return {_mm_mul_pd(a.v, b.v)}; }
inline D2 operator/(D2 a, D2 b) { return {_mm_div_pd(a.v, b.v)}; }

struct F4 {
  __m128 v;
};
inline F4 operator+(F4 a, F4 b) { return {_mm_add_ps(a.v, b.v)}; }
inline F4 operator-(F4 a, F4 b) { return {_mm_sub_ps(a.v, b.v)}; }
inline F4 operator*(F4 a, F4 b) { return {_mm_mul_ps(a.v, b.v)}; }
inline F4 operator/(F4 a, F4 b) { return {_mm_div_ps(a.v, b.v)}; }

struct Sse2Lanes {
  using D = D2;
  using F = F4;
  static constexpr bool kLatticeInLanes = false;  // the lattice lookup per point (Continents::lookUp)
  static constexpr int kDoubles = 2, kFloats = 4;
  static D load(const double* p) { return {_mm_loadu_pd(p)}; }
  static void store(double* p, D v) { _mm_storeu_pd(p, v.v); }
  static void store(float* p, F v) { _mm_storeu_ps(p, v.v); }
  static D set(double x) { return {_mm_set1_pd(x)}; }
  static F set(float x) { return {_mm_set1_ps(x)}; }
  static D floor(D v) {
    double lanes[2];
    _mm_storeu_pd(lanes, v.v);
    return {_mm_set_pd(std::floor(lanes[1]), std::floor(lanes[0]))};
  }
  // The erosion kernel's (erosion_kernel_lanes.h): comparisons, a choice per lane, sqrt, and whole
  // numbers' indices.
  using Mask = D2;
  static Mask less(D a, D b) { return {_mm_cmplt_pd(a.v, b.v)}; }
  static Mask equal(D a, D b) { return {_mm_cmpeq_pd(a.v, b.v)}; }
  static D select(Mask m, D ifTrue, D ifFalse) { return {_mm_or_pd(_mm_and_pd(m.v, ifTrue.v), _mm_andnot_pd(m.v, ifFalse.v))}; }
  static D sqrt(D v) { return {_mm_sqrt_pd(v.v)}; }
  static D abs(D v) { return {_mm_andnot_pd(_mm_set1_pd(-0.0), v.v)}; }
  static D max(D a, D b) { return {_mm_max_pd(a.v, b.v)}; }  // a > b ? a : b
  static void indices(D v, std::int32_t* out) { _mm_storel_epi64(reinterpret_cast<__m128i*>(out), _mm_cvttpd_epi32(v.v)); }
  static void corners(const double* p, const std::int32_t* k, D& a, D& b, D& c, D& d) {
    const double *r0 = p + 4 * k[0], *r1 = p + 4 * k[1];
    const __m128d lo0 = _mm_loadu_pd(r0), hi0 = _mm_loadu_pd(r0 + 2), lo1 = _mm_loadu_pd(r1), hi1 = _mm_loadu_pd(r1 + 2);
    a = {_mm_unpacklo_pd(lo0, lo1)};
    b = {_mm_unpackhi_pd(lo0, lo1)};
    c = {_mm_unpacklo_pd(hi0, hi1)};
    d = {_mm_unpackhi_pd(hi0, hi1)};
  }
  static F floats(const double* p) { return {_mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(p)), _mm_cvtpd_ps(_mm_loadu_pd(p + 2)))}; }
  static F negate(F v) { return {_mm_xor_ps(v.v, _mm_set1_ps(-0.0f))}; }
  static bool allAtMost(F v, float e) { return _mm_movemask_ps(_mm_cmple_ps(v.v, _mm_set1_ps(e))) == 0xf; }
  static bool allAtLeast(F v, float e) { return _mm_movemask_ps(_mm_cmpge_ps(v.v, _mm_set1_ps(e))) == 0xf; }
  static F sqrt(F v) { return {_mm_sqrt_ps(v.v)}; }
  static F maxOf(F x, F lo) { return {_mm_max_ps(lo.v, x.v)}; }  // lo > x ? lo : x
  static F minOf(F x, F hi) { return {_mm_min_ps(hi.v, x.v)}; }  // hi < x ? hi : x
  static void storeRgba(std::uint32_t* p, F r, F g, F b) {
    const __m128i rgba = _mm_or_si128(
        _mm_or_si128(_mm_cvttps_epi32(r.v), _mm_slli_epi32(_mm_cvttps_epi32(g.v), 8)),
        _mm_or_si128(_mm_slli_epi32(_mm_cvttps_epi32(b.v), 16), _mm_set1_epi32(static_cast<int>(0xff000000u))));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), rgba);
  }
};

}  // namespace
}  // namespace sky
