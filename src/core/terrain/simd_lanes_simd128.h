// The lane type of WebAssembly SIMD128 (files compiled with -msimd128): 2 doubles, 4 floats per lane.
// The kernels (classic_kernel_lanes.h, continents_kernel_lanes.h) are written over it; each
// operation is the IEEE one per lane. Internal linkage: each file that includes it has its own copy.
#pragma once

#include <wasm_simd128.h>
#include <cstdint>

namespace sky {
namespace {

struct D2 {
  v128_t v;
};
inline D2 operator+(D2 a, D2 b) { return {wasm_f64x2_add(a.v, b.v)}; }
inline D2 operator-(D2 a, D2 b) { return {wasm_f64x2_sub(a.v, b.v)}; }
inline D2 operator*(D2 a, D2 b) { return {wasm_f64x2_mul(a.v, b.v)}; }
inline D2 operator/(D2 a, D2 b) { return {wasm_f64x2_div(a.v, b.v)}; }

struct F4 {
  v128_t v;
};
inline F4 operator+(F4 a, F4 b) { return {wasm_f32x4_add(a.v, b.v)}; }
inline F4 operator-(F4 a, F4 b) { return {wasm_f32x4_sub(a.v, b.v)}; }
inline F4 operator*(F4 a, F4 b) { return {wasm_f32x4_mul(a.v, b.v)}; }
inline F4 operator/(F4 a, F4 b) { return {wasm_f32x4_div(a.v, b.v)}; }

// 4 32-bit integers: two D2's points (the lattice lookup's cells and hashes).
struct I4 {
  v128_t v;
};
inline I4 operator+(I4 a, I4 b) { return {wasm_i32x4_add(a.v, b.v)}; }
inline I4 operator-(I4 a, I4 b) { return {wasm_i32x4_sub(a.v, b.v)}; }
inline I4 operator*(I4 a, I4 b) { return {wasm_i32x4_mul(a.v, b.v)}; }  // the low 32 bits
inline I4 operator^(I4 a, I4 b) { return {wasm_v128_xor(a.v, b.v)}; }
inline I4 operator&(I4 a, I4 b) { return {wasm_v128_and(a.v, b.v)}; }
inline I4 operator|(I4 a, I4 b) { return {wasm_v128_or(a.v, b.v)}; }

struct Simd128Lanes {
  using D = D2;
  using F = F4;
  static constexpr int kDoubles = 2, kFloats = 4;
  static D load(const double* p) { return {wasm_v128_load(p)}; }
  static void store(double* p, D v) { wasm_v128_store(p, v.v); }
  static void store(float* p, F v) { wasm_v128_store(p, v.v); }
  static D set(double x) { return {wasm_f64x2_splat(x)}; }
  static F set(float x) { return {wasm_f32x4_splat(x)}; }
  // The lattice lookup in lanes (continents_kernel_lanes.h): kInts points at a time.
  using I = I4;
  static constexpr bool kLatticeInLanes = true;
  static constexpr int kInts = 4;
  static I set(std::uint32_t x) { return {wasm_i32x4_splat(static_cast<int>(x))}; }
  static D floor(D v) { return {wasm_f64x2_floor(v.v)}; }
  // The erosion kernel's (erosion_kernel_lanes.h): comparisons, a choice per lane, sqrt, and whole
  // numbers' indices.
  using Mask = D2;
  static Mask less(D a, D b) { return {wasm_f64x2_lt(a.v, b.v)}; }
  static Mask equal(D a, D b) { return {wasm_f64x2_eq(a.v, b.v)}; }
  static D select(Mask m, D ifTrue, D ifFalse) { return {wasm_v128_bitselect(ifTrue.v, ifFalse.v, m.v)}; }
  static D sqrt(D v) { return {wasm_f64x2_sqrt(v.v)}; }
  static D abs(D v) { return {wasm_f64x2_abs(v.v)}; }
  static D max(D a, D b) { return {wasm_f64x2_pmax(b.v, a.v)}; }  // b < a ? a : b
  static void indices(D v, std::int32_t* out) {
    const v128_t i = wasm_i32x4_trunc_sat_f64x2_zero(v.v);
    out[0] = wasm_i32x4_extract_lane(i, 0);
    out[1] = wasm_i32x4_extract_lane(i, 1);
  }
  static void corners(const double* p, const std::int32_t* k, D& a, D& b, D& c, D& d) {
    const double *r0 = p + 4 * k[0], *r1 = p + 4 * k[1];
    const v128_t lo0 = wasm_v128_load(r0), hi0 = wasm_v128_load(r0 + 2), lo1 = wasm_v128_load(r1), hi1 = wasm_v128_load(r1 + 2);
    a = {wasm_i64x2_shuffle(lo0, lo1, 0, 2)};
    b = {wasm_i64x2_shuffle(lo0, lo1, 1, 3)};
    c = {wasm_i64x2_shuffle(hi0, hi1, 0, 2)};
    d = {wasm_i64x2_shuffle(hi0, hi1, 1, 3)};
  }
  // Whole numbers below 2^31 in size, exactly, v[0]'s in the low half.
  static I cells(const D v[2]) {
    return {wasm_i64x2_shuffle(wasm_i32x4_trunc_sat_f64x2_zero(v[0].v), wasm_i32x4_trunc_sat_f64x2_zero(v[1].v), 0, 2)};
  }
  static void doubles(I v, D out[2]) {
    out[0] = {wasm_f64x2_convert_low_i32x4(v.v)};
    out[1] = {wasm_f64x2_convert_low_i32x4(wasm_i64x2_shuffle(v.v, v.v, 1, 1))};
  }
  template <int n>
  static I shiftRight(I v) { return {wasm_u32x4_shr(v.v, n)}; }  // logical
  static I lessThan(I a, I b) { return {wasm_i32x4_lt(a.v, b.v)}; }  // all ones where a < b
  static I andNot(I mask, I v) { return {wasm_v128_andnot(v.v, mask.v)}; }  // ~mask & v
  static F floats(const double* p) {
    // Each demotion fills the low two floats; the two low halves side by side.
    return {wasm_i64x2_shuffle(wasm_f32x4_demote_f64x2_zero(wasm_v128_load(p)),
                               wasm_f32x4_demote_f64x2_zero(wasm_v128_load(p + 2)), 0, 2)};
  }
  static F negate(F v) { return {wasm_f32x4_neg(v.v)}; }
  static bool allAtMost(F v, float e) { return wasm_i32x4_all_true(wasm_f32x4_le(v.v, wasm_f32x4_splat(e))); }
  static bool allAtLeast(F v, float e) { return wasm_i32x4_all_true(wasm_f32x4_ge(v.v, wasm_f32x4_splat(e))); }
  static F sqrt(F v) { return {wasm_f32x4_sqrt(v.v)}; }
  static F maxOf(F x, F lo) { return {wasm_f32x4_pmax(x.v, lo.v)}; }  // x < lo ? lo : x
  static F minOf(F x, F hi) { return {wasm_f32x4_pmin(x.v, hi.v)}; }  // hi < x ? hi : x
  static void storeRgba(std::uint32_t* p, F r, F g, F b) {
    const v128_t rgba = wasm_v128_or(
        wasm_v128_or(wasm_i32x4_trunc_sat_f32x4(r.v), wasm_i32x4_shl(wasm_i32x4_trunc_sat_f32x4(g.v), 8)),
        wasm_v128_or(wasm_i32x4_shl(wasm_i32x4_trunc_sat_f32x4(b.v), 16), wasm_i32x4_splat(static_cast<int>(0xff000000u))));
    wasm_v128_store(p, rgba);
  }
};

}  // namespace
}  // namespace sky
