// The lane type of AVX2: 4 doubles, 8 floats per lane; only for files compiled with -mavx2 (not -mfma: no fused
// multiply-add), which run only where the CPU has AVX2 (classic_kernel.cpp asks it).
// The kernels (classic_kernel_lanes.h, continents_kernel_lanes.h) are written over it; each
// operation is the IEEE one per lane. Internal linkage: each file that includes it has its own copy.
#pragma once

#include <immintrin.h>
#include <cstdint>

namespace sky {
namespace {

struct D4 {
  __m256d v;
};
inline D4 operator+(D4 a, D4 b) { return {_mm256_add_pd(a.v, b.v)}; }
inline D4 operator-(D4 a, D4 b) { return {_mm256_sub_pd(a.v, b.v)}; }
inline D4 operator*(D4 a, D4 b) { return {_mm256_mul_pd(a.v, b.v)}; }
inline D4 operator/(D4 a, D4 b) { return {_mm256_div_pd(a.v, b.v)}; }

struct F8 {
  __m256 v;
};
inline F8 operator+(F8 a, F8 b) { return {_mm256_add_ps(a.v, b.v)}; }
inline F8 operator-(F8 a, F8 b) { return {_mm256_sub_ps(a.v, b.v)}; }
inline F8 operator*(F8 a, F8 b) { return {_mm256_mul_ps(a.v, b.v)}; }
inline F8 operator/(F8 a, F8 b) { return {_mm256_div_ps(a.v, b.v)}; }

// 8 32-bit integers: two D4's points (the lattice lookup's cells and hashes).
struct I8 {
  __m256i v;
};
inline I8 operator+(I8 a, I8 b) { return {_mm256_add_epi32(a.v, b.v)}; }
inline I8 operator-(I8 a, I8 b) { return {_mm256_sub_epi32(a.v, b.v)}; }
inline I8 operator*(I8 a, I8 b) { return {_mm256_mullo_epi32(a.v, b.v)}; }  // the low 32 bits
inline I8 operator^(I8 a, I8 b) { return {_mm256_xor_si256(a.v, b.v)}; }
inline I8 operator&(I8 a, I8 b) { return {_mm256_and_si256(a.v, b.v)}; }
inline I8 operator|(I8 a, I8 b) { return {_mm256_or_si256(a.v, b.v)}; }

struct Avx2Lanes {
  using D = D4;
  using F = F8;
  static constexpr int kDoubles = 4, kFloats = 8;
  static D load(const double* p) { return {_mm256_loadu_pd(p)}; }
  static void store(double* p, D v) { _mm256_storeu_pd(p, v.v); }
  static void store(float* p, F v) { _mm256_storeu_ps(p, v.v); }
  static D set(double x) { return {_mm256_set1_pd(x)}; }
  static F set(float x) { return {_mm256_set1_ps(x)}; }
  // The lattice lookup in lanes (continents_kernel_lanes.h): kInts points at a time.
  using I = I8;
  static constexpr bool kLatticeInLanes = true;
  static constexpr int kInts = 8;
  static I set(std::uint32_t x) { return {_mm256_set1_epi32(static_cast<int>(x))}; }
  static D floor(D v) { return {_mm256_floor_pd(v.v)}; }
  // The erosion kernel's (erosion_kernel_lanes.h): comparisons, a choice per lane, sqrt, and whole
  // numbers' indices.
  using Mask = D4;
  static Mask less(D a, D b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
  static Mask equal(D a, D b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)}; }
  static D select(Mask m, D ifTrue, D ifFalse) { return {_mm256_blendv_pd(ifFalse.v, ifTrue.v, m.v)}; }
  static D sqrt(D v) { return {_mm256_sqrt_pd(v.v)}; }
  static D abs(D v) { return {_mm256_andnot_pd(_mm256_set1_pd(-0.0), v.v)}; }
  static D max(D a, D b) { return {_mm256_max_pd(a.v, b.v)}; }  // a > b ? a : b
  static void indices(D v, std::int32_t* out) { _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm256_cvttpd_epi32(v.v)); }
  // Four loads and a 4 x 4 transpose: faster here than four gather instructions (vgatherdpd).
  static void corners(const double* p, const std::int32_t* k, D& a, D& b, D& c, D& d) {
    const __m256d r0 = _mm256_loadu_pd(p + 4 * k[0]), r1 = _mm256_loadu_pd(p + 4 * k[1]);
    const __m256d r2 = _mm256_loadu_pd(p + 4 * k[2]), r3 = _mm256_loadu_pd(p + 4 * k[3]);
    const __m256d ac01 = _mm256_unpacklo_pd(r0, r1), bd01 = _mm256_unpackhi_pd(r0, r1);  // a0 a1 c0 c1, b0 b1 d0 d1
    const __m256d ac23 = _mm256_unpacklo_pd(r2, r3), bd23 = _mm256_unpackhi_pd(r2, r3);
    a = {_mm256_permute2f128_pd(ac01, ac23, 0x20)};
    b = {_mm256_permute2f128_pd(bd01, bd23, 0x20)};
    c = {_mm256_permute2f128_pd(ac01, ac23, 0x31)};
    d = {_mm256_permute2f128_pd(bd01, bd23, 0x31)};
  }
  // Whole numbers below 2^31 in size, exactly, v[0]'s in the low half.
  static I cells(const D v[2]) { return {_mm256_set_m128i(_mm256_cvttpd_epi32(v[1].v), _mm256_cvttpd_epi32(v[0].v))}; }
  static void doubles(I v, D out[2]) {
    out[0] = {_mm256_cvtepi32_pd(_mm256_castsi256_si128(v.v))};
    out[1] = {_mm256_cvtepi32_pd(_mm256_extracti128_si256(v.v, 1))};
  }
  template <int n>
  static I shiftRight(I v) { return {_mm256_srli_epi32(v.v, n)}; }  // logical
  static I lessThan(I a, I b) { return {_mm256_cmpgt_epi32(b.v, a.v)}; }  // all ones where a < b
  static I andNot(I mask, I v) { return {_mm256_andnot_si256(mask.v, v.v)}; }  // ~mask & v
  static F floats(const double* p) {
    return {_mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(_mm256_loadu_pd(p))),
                                 _mm256_cvtpd_ps(_mm256_loadu_pd(p + 4)), 1)};
  }
  static F negate(F v) { return {_mm256_xor_ps(v.v, _mm256_set1_ps(-0.0f))}; }
  static bool allAtMost(F v, float e) { return _mm256_movemask_ps(_mm256_cmp_ps(v.v, _mm256_set1_ps(e), _CMP_LE_OQ)) == 0xff; }
  static bool allAtLeast(F v, float e) { return _mm256_movemask_ps(_mm256_cmp_ps(v.v, _mm256_set1_ps(e), _CMP_GE_OQ)) == 0xff; }
  static F sqrt(F v) { return {_mm256_sqrt_ps(v.v)}; }
  static F maxOf(F x, F lo) { return {_mm256_max_ps(lo.v, x.v)}; }  // lo > x ? lo : x
  static F minOf(F x, F hi) { return {_mm256_min_ps(hi.v, x.v)}; }  // hi < x ? hi : x
  static void storeRgba(std::uint32_t* p, F r, F g, F b) {
    const __m256i rgba = _mm256_or_si256(
        _mm256_or_si256(_mm256_cvttps_epi32(r.v), _mm256_slli_epi32(_mm256_cvttps_epi32(g.v), 8)),
        _mm256_or_si256(_mm256_slli_epi32(_mm256_cvttps_epi32(b.v), 16),
                        _mm256_set1_epi32(static_cast<int>(0xff000000u))));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), rgba);
  }
};

}  // namespace
}  // namespace sky
