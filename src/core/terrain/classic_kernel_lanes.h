// The classic kernel written once over a lane type L (classic_kernel.h), included by one file
// per instruction set. L provides a lane of doubles D and of floats F with + - * (and / and
// sqrt for F), exactly as IEEE single operations per lane, and:
//   L::kDoubles, L::kFloats     lanes per D and per F
//   L::load(p), L::store(p, v)  kDoubles doubles at p (unaligned)
//   L::set(x)                   every lane x (double or float)
//   L::floor(v)                 the whole number below, exactly (std::floor)
//   L::corners(p, k, a, b, c, d) the four doubles at p + 4 k[j] of the lanes j, each in a lane of a, b, c
//                               and d (kDoubles 32-bit indices at k)
//   L::floats(p)                kFloats doubles at p rounded to float (as static_cast<float>)
//   L::negate(v)                the sign flipped (-x, also of zeros)
//   L::allAtMost(v, e), L::allAtLeast(v, e): whether every lane v <= e, v >= e (false for NaN)
//   L::sqrt(v)                  correctly rounded square root
//   L::maxOf(x, lo)             x < lo ? lo : x   (glm::max, std::clamp: the same lane for zeros)
//   L::minOf(x, hi)             hi < x ? hi : x   (glm::min)
//   L::store(p, F), L::storeRgba(p, r, g, b): floats, and bytes truncated from r, g, b packed.
// The code below is noise.h's latticeAxis, gradientNoise and Fbm::sample and terrain_colour.cpp's
// terrainLandColour term for term, so every lane gives the scalar path's bits. Internal linkage:
// each file has its own copy.
#pragma once

#include "core/terrain/classic_kernel.h"

namespace sky::classic_kernel {
namespace {

// The first lanes' grid indices (k = 0, 1, ...), as doubles.
alignas(32) constexpr double kFirstIndices[4] = {0.0, 1.0, 2.0, 3.0};

template <class L>
void latticeAxesLanes(double origin, double step, double frequency, int count, const AxisArrays& out) {
  using D = typename L::D;
  const D o = L::set(origin), s = L::set(step), f = L::set(frequency);
  D k = L::load(kFirstIndices);
  for (int c = 0; c < count; c += L::kDoubles, k = k + L::set(static_cast<double>(L::kDoubles))) {
    // The world coordinate exactly as heightAt() forms it (origin + index * step), then latticeAxis.
    const D u = (o + k * s) * f;
    const D cell = L::floor(u);
    const D t = u - cell;
    L::store(out.cell + c, cell);
    L::store(out.t + c, t);
    // fade(t) = t t t (t (t 6 - 15) + 10), fadeDerivative(t) = 30 t t (t (t - 2) + 1).
    L::store(out.w + c, t * t * t * (t * (t * L::set(6.0) - L::set(15.0)) + L::set(10.0)));
    L::store(out.dw + c, L::set(30.0) * t * t * (t * (t - L::set(2.0)) + L::set(1.0)));
  }
}

// The column terms of kDoubles columns lie side by side: term j of the columns from c at
// terms[c * kColumnTerms + j * kDoubles].
template <class L>
void columnTermsLanes(const double* gradients, const std::int32_t* corner, const double* t, const double* w,
                      const double* dw, int count, double* __restrict terms) {
  using D = typename L::D;
  constexpr int n = L::kDoubles;
  for (int c = 0; c < count; c += n) {
    const std::int32_t* k = corner + c;
    D gx00, gz00, gx01, gz01, gx10, gz10, gx11, gz11;
    L::corners(gradients, k, gx00, gz00, gx01, gz01);
    L::corners(gradients + kCornerGradient, k, gx10, gz10, gx11, gz11);
    const D tx0 = L::load(t + c), tx1 = tx0 - L::set(1.0), wx = L::load(w + c);
    double* out = terms + c * kColumnTerms;
    L::store(out + 0 * n, gx00 * tx0);
    L::store(out + 1 * n, gx10 * tx1);
    L::store(out + 2 * n, gx01 * tx0);
    L::store(out + 3 * n, gx11 * tx1);
    L::store(out + 4 * n, gz00);
    L::store(out + 5 * n, gz10);
    L::store(out + 6 * n, gz01);
    L::store(out + 7 * n, gz11);
    L::store(out + 8 * n, wx);
    L::store(out + 9 * n, L::load(dw + c));
    L::store(out + 10 * n, gx00 + (gx10 - gx00) * wx);
    L::store(out + 11 * n, gx01 - gx00);
    L::store(out + 12 * n, (gx00 - gx10 - gx01 + gx11) * wx);
    L::store(out + 13 * n, gz00 + (gz10 - gz00) * wx);
    L::store(out + 14 * n, gz01 - gz00);
    L::store(out + 15 * n, (gz00 - gz10 - gz01 + gz11) * wx);
  }
}

template <class L>
void sumOctavesLanes(const double* const* terms, const RowTerms* rows, int octaves, double offset, int count,
                     double* __restrict value, double* __restrict ddx, double* __restrict ddz) {
  using D = typename L::D;
  constexpr int n = L::kDoubles;
  for (int c = 0; c < count; c += n) {
    // The sums stay in registers over the octaves, added in Fbm::sample's order.
    D sum = L::set(offset), sumDdx = L::set(0.0), sumDdz = L::set(0.0);
    for (int i = 0; i < octaves; ++i) {
      const double* p = terms[i] + c * kColumnTerms;
      const RowTerms& row = rows[i];
      const D tz0 = L::set(row.tz0), tz1 = L::set(row.tz1), wz = L::set(row.wz);
      // Corner contributions: dot(gradient, offset from corner).
      const D n00 = L::load(p + 0 * n) + L::load(p + 4 * n) * tz0;
      const D n10 = L::load(p + 1 * n) + L::load(p + 5 * n) * tz0;
      const D n01 = L::load(p + 2 * n) + L::load(p + 6 * n) * tz1;
      const D n11 = L::load(p + 3 * n) + L::load(p + 7 * n) * tz1;
      const D b = n10 - n00;
      const D cc = n01 - n00;
      // gradientNoise's n00 - n10 - n01 + n11 is, rounding for rounding, n11 - (b + n01): IEEE
      // subtraction is sign-symmetric, so only a zero's sign can differ, which no sum below keeps.
      const D d = n11 - (b + n01);
      const D wx = L::load(p + 8 * n);
      const D noise = n00 + b * wx + cc * wz + d * wx * wz;
      const D gx = L::load(p + 10 * n) + L::load(p + 11 * n) * wz + L::load(p + 12 * n) * wz;
      const D gz = L::load(p + 13 * n) + L::load(p + 14 * n) * wz + L::load(p + 15 * n) * wz;
      const D noiseDdx = gx + (b + d * wz) * L::load(p + 9 * n);
      const D noiseDdz = gz + (cc + d * wx) * L::set(row.dwz);
      sum = sum + L::set(row.amplitude) * noise;
      sumDdx = sumDdx + L::set(row.amplitudeFrequency) * noiseDdx;
      sumDdz = sumDdz + L::set(row.amplitudeFrequency) * noiseDdz;
    }
    L::store(value + c, sum);
    L::store(ddx + c, sumDdx);
    L::store(ddz + c, sumDdz);
  }
}

// glm::smoothstep(e0, e1, x): clamp((x - e0) / (e1 - e0), 0, 1), then t^2 (3 - 2t).
template <class L>
typename L::F smoothstepLanes(float e0, float e1, typename L::F x) {
  using F = typename L::F;
  const F t = L::minOf(L::maxOf((x - L::set(e0)) / L::set(e1 - e0), L::set(0.0f)), L::set(1.0f));
  return t * t * (L::set(3.0f) - L::set(2.0f) * t);
}

// glm::mix(x, y, a) of one colour channel: x (1 - a) + y a.
template <class L>
typename L::F mixLanes(typename L::F x, float y, typename L::F a) {
  return x * (L::set(1.0f) - a) + L::set(y) * a;
}

// std::clamp(v, 0, 1) * 255 + 0.5, before the truncation to a byte.
template <class L>
typename L::F byteLanes(typename L::F v) {
  return L::minOf(L::maxOf(v, L::set(0.0f)), L::set(1.0f)) * L::set(255.0f) + L::set(0.5f);
}

// The band every vertex of the lanes is in, where they are all in one and none on a cliff: grass,
// rock or snow, whose colour the blends give there bit for bit (a smoothstep is exactly 0 at and
// below its lower edge and exactly 1 at and above its upper edge, and a blend of positive colours
// by 0 or 1 is exactly its end), so the divisions of the smoothsteps can be skipped. Null
// otherwise (NaN too).
template <class L>
const float* oneBand(typename L::F h, typename L::F steepness, const ClassicColourTable& k) {
  const bool noCliff = L::allAtMost(steepness, k.cliffSteepFrom) || L::allAtMost(h, k.cliffHeightFrom);
  if (!noCliff) return nullptr;
  if (L::allAtMost(h, k.rockFrom) && L::allAtMost(h, k.snowFrom)) return k.grass;
  if (L::allAtLeast(h, k.rockTo) && L::allAtMost(h, k.snowFrom)) return k.rock;
  if (L::allAtLeast(h, k.rockTo) && L::allAtLeast(h, k.snowTo)) return k.snow;
  return nullptr;
}

template <class L>
void finishLanes(const double* value, const double* ddx, const double* ddz, int count, const ClassicColourTable& k,
                 const VertexOut& out) {
  using F = typename L::F;
  const F one = L::set(1.0f);
  for (int i = 0; i < count; i += L::kFloats) {
    const F h = L::floats(value + i);
    // glm::normalize(vec3(-ddx, 1, -ddz)): v * (1 / sqrt(dot(v, v))), the dot as (x x + y y) + z z.
    const F x = L::negate(L::floats(ddx + i)), z = L::negate(L::floats(ddz + i));
    const F inverse = one / L::sqrt(x * x + one * one + z * z);
    const F nx = x * inverse, ny = one * inverse, nz = z * inverse;
    // terrainLandColour(h, 1 - ny): grass, rock from rockFrom, snow from snowFrom, rock on cliffs.
    const F steepness = one - ny;
    F channel[3];
    if (const float* band = oneBand<L>(h, steepness, k)) {
      for (int ch = 0; ch < 3; ++ch) channel[ch] = byteLanes<L>(L::set(band[ch]));
    } else {
      const F rock = smoothstepLanes<L>(k.rockFrom, k.rockTo, h);
      const F snow = smoothstepLanes<L>(k.snowFrom, k.snowTo, h);
      const F cliff = smoothstepLanes<L>(k.cliffSteepFrom, k.cliffSteepTo, steepness) *
                      smoothstepLanes<L>(k.cliffHeightFrom, k.cliffHeightTo, h);
      for (int ch = 0; ch < 3; ++ch) {
        F c = mixLanes<L>(L::set(k.grass[ch]), k.rock[ch], rock);
        c = mixLanes<L>(c, k.snow[ch], snow);
        channel[ch] = byteLanes<L>(mixLanes<L>(c, k.rock[ch], cliff));
      }
    }
    L::store(out.height + i, h);
    L::store(out.nx + i, nx);
    L::store(out.ny + i, ny);
    L::store(out.nz + i, nz);
    L::storeRgba(out.rgba + i, channel[0], channel[1], channel[2]);
  }
}

template <class L>
constexpr Kernel kernelOf() {
  return {L::kDoubles, L::kFloats, &latticeAxesLanes<L>, &columnTermsLanes<L>, &sumOctavesLanes<L>, &finishLanes<L>};
}

}  // namespace
}  // namespace sky::classic_kernel
