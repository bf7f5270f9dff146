// The classic kernel written once over a lane type L (classic_kernel.h), included by one file
// per instruction set. L provides a lane of doubles D and of floats F with + - * (and / and
// sqrt for F), exactly as IEEE single operations per lane, and:
//   L::kDoubles, L::kFloats     lanes per D and per F
//   L::load(p), L::store(p, v)  kDoubles doubles at p (unaligned)
//   L::set(x)                   every lane x (double or float)
//   L::floats(p)                kFloats doubles at p rounded to float (as static_cast<float>)
//   L::negate(v)                the sign flipped (-x, also of zeros)
//   L::sqrt(v)                  correctly rounded square root
//   L::maxOf(x, lo)             x < lo ? lo : x   (glm::max, std::clamp: the same lane for zeros)
//   L::minOf(x, hi)             hi < x ? hi : x   (glm::min)
//   L::store(p, F), L::storeRgba(p, r, g, b): floats, and bytes truncated from r, g, b packed.
// The code below is noise.h's gradientNoise and terrain_colour.cpp's terrainLandColour term for
// term, so every lane gives the scalar path's bits. Internal linkage: each file has its own copy.
#pragma once

#include "core/terrain/classic_kernel.h"

namespace sky::classic_kernel {
namespace {

template <class L>
void accumulateRowLanes(const ColumnTerms& t, const RowTerms& row, int count, double* __restrict value,
                        double* __restrict ddx, double* __restrict ddz) {
  using D = typename L::D;
  // The column arrays in locals: the compiler need not reload them after each store.
  const double *nx00 = t.nx00, *nx10 = t.nx10, *nx01 = t.nx01, *nx11 = t.nx11;
  const double *gz00 = t.gz00, *gz10 = t.gz10, *gz01 = t.gz01, *gz11 = t.gz11;
  const double *wxs = t.wx, *dwx = t.dwx, *gxA = t.gxA, *gxB = t.gxB, *gxC = t.gxC, *gzA = t.gzA, *gzB = t.gzB,
               *gzC = t.gzC;
  const D tz0 = L::set(row.tz0), tz1 = L::set(row.tz1), wz = L::set(row.wz), dwz = L::set(row.dwz);
  const D a = L::set(row.amplitude), af = L::set(row.amplitudeFrequency);
  for (int c = 0; c < count; c += L::kDoubles) {
    // Corner contributions: dot(gradient, offset from corner).
    const D n00 = L::load(nx00 + c) + L::load(gz00 + c) * tz0;
    const D n10 = L::load(nx10 + c) + L::load(gz10 + c) * tz0;
    const D n01 = L::load(nx01 + c) + L::load(gz01 + c) * tz1;
    const D n11 = L::load(nx11 + c) + L::load(gz11 + c) * tz1;
    const D b = n10 - n00;
    const D cc = n01 - n00;
    const D d = n00 - n10 - n01 + n11;
    const D wx = L::load(wxs + c);
    const D noise = n00 + b * wx + cc * wz + d * wx * wz;
    const D gx = L::load(gxA + c) + L::load(gxB + c) * wz + L::load(gxC + c) * wz;
    const D gz = L::load(gzA + c) + L::load(gzB + c) * wz + L::load(gzC + c) * wz;
    const D noiseDdx = gx + (b + d * wz) * L::load(dwx + c);
    const D noiseDdz = gz + (cc + d * wx) * dwz;
    L::store(value + c, L::load(value + c) + a * noise);
    L::store(ddx + c, L::load(ddx + c) + af * noiseDdx);
    L::store(ddz + c, L::load(ddz + c) + af * noiseDdz);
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
    const F rock = smoothstepLanes<L>(k.rockFrom, k.rockTo, h);
    const F snow = smoothstepLanes<L>(k.snowFrom, k.snowTo, h);
    const F cliff = smoothstepLanes<L>(k.cliffSteepFrom, k.cliffSteepTo, steepness) *
                    smoothstepLanes<L>(k.cliffHeightFrom, k.cliffHeightTo, h);
    F channel[3];
    for (int ch = 0; ch < 3; ++ch) {
      F c = mixLanes<L>(L::set(k.grass[ch]), k.rock[ch], rock);
      c = mixLanes<L>(c, k.snow[ch], snow);
      channel[ch] = byteLanes<L>(mixLanes<L>(c, k.rock[ch], cliff));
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
  return {L::kDoubles, L::kFloats, &accumulateRowLanes<L>, &finishLanes<L>};
}

}  // namespace
}  // namespace sky::classic_kernel
