// The continents kernel written once over a lane type L (simd_lanes_*.h: D with + - * /, L::load,
// L::store, L::set), included by one file per instruction set. The code below is noise.h's
// perlinNoiseJet from the lattice lookup on, Continents::octave, and one pass of the detail loop of
// Continents::sample, term for term, so every lane gives the scalar path's bits.
#pragma once

#include "core/terrain/continents_kernel.h"

namespace sky::continents_kernel {
namespace {

// Continents::octave(o, x, z) at points i to i + L::kDoubles - 1: perlinNoiseJet from the lattice
// lookup on, turned to world x and z; jet[0..5] value, ddx, ddz, dxx, dxz, dzz.
template <class L>
void octaveAt(const OctaveTerms& o, const Lattice& lattice, int i, typename L::D jet[6]) {
  using D = typename L::D;
  const D one = L::set(1.0), two = L::set(2.0), six = L::set(6.0), fifteen = L::set(15.0), ten = L::set(10.0),
          thirty = L::set(30.0), sixty = L::set(60.0), three = L::set(3.0);
  const D fc = L::set(o.fc), fs = L::set(o.fs), fcfc = L::set(o.fcfc), fsfs = L::set(o.fsfs), twoFcFs = L::set(o.twoFcFs),
          fcFs = L::set(o.fcFs), fcfcMinusFsfs = L::set(o.fcfcMinusFsfs);
  // perlinNoiseJet: the fade of each axis (fade, fadeDerivative, fadeSecondDerivative).
  const D tx = L::load(lattice.tx + i), tz = L::load(lattice.tz + i);
  const D wx = tx * tx * tx * (tx * (tx * six - fifteen) + ten), wz = tz * tz * tz * (tz * (tz * six - fifteen) + ten);
  const D dwx = thirty * tx * tx * (tx * (tx - two) + one), dwz = thirty * tz * tz * (tz * (tz - two) + one);
  const D ddwx = sixty * tx * (tx * (two * tx - three) + one), ddwz = sixty * tz * (tz * (two * tz - three) + one);
  const D tx0 = tx, tx1 = tx - one, tz0 = tz, tz1 = tz - one;
  const D gx00 = L::load(lattice.gx[0] + i), gx10 = L::load(lattice.gx[1] + i), gx01 = L::load(lattice.gx[2] + i),
          gx11 = L::load(lattice.gx[3] + i);
  const D gz00 = L::load(lattice.gz[0] + i), gz10 = L::load(lattice.gz[1] + i), gz01 = L::load(lattice.gz[2] + i),
          gz11 = L::load(lattice.gz[3] + i);
  const D n00 = gx00 * tx0 + gz00 * tz0;
  const D n10 = gx10 * tx1 + gz10 * tz0;
  const D n01 = gx01 * tx0 + gz01 * tz1;
  const D n11 = gx11 * tx1 + gz11 * tz1;
  const D b = n10 - n00;
  const D c = n01 - n00;
  const D d = n00 - n10 - n01 + n11;
  const D bx = gx10 - gx00, bz = gz10 - gz00;
  const D cx = gx01 - gx00, cz = gz01 - gz00;
  const D dx = gx00 - gx10 - gx01 + gx11;
  const D dz = gz00 - gz10 - gz01 + gz11;
  const D gx = gx00 + bx * wx + cx * wz + dx * wx * wz;
  const D gz = gz00 + bz * wx + cz * wz + dz * wx * wz;
  const D nValue = n00 + b * wx + c * wz + d * wx * wz;
  const D nDdx = gx + (b + d * wz) * dwx;
  const D nDdz = gz + (c + d * wx) * dwz;
  const D nDxx = two * (bx + dx * wz) * dwx + (b + d * wz) * ddwx;
  const D nDzz = two * (cz + dz * wx) * dwz + (c + d * wx) * ddwz;
  const D nDxz = (bz + dz * wz) * dwx + (cx + dx * wx) * dwz + d * dwx * dwz;
  // Continents::octave: the noise's derivatives turned to world x and z.
  jet[0] = nValue;
  jet[1] = fc * nDdx + fs * nDdz;
  jet[2] = fc * nDdz - fs * nDdx;
  jet[3] = fcfc * nDxx + twoFcFs * nDxz + fsfs * nDzz;
  jet[4] = fcFs * (nDzz - nDxx) + fcfcMinusFsfs * nDxz;
  jet[5] = fsfs * nDxx - twoFcFs * nDxz + fcfc * nDzz;
}

template <class L>
void octaveLanes(const OctaveTerms& o, const Lattice& lattice, int count, double* const jet[6]) {
  for (int i = 0; i < count; i += L::kDoubles) {
    typename L::D j[6];
    octaveAt<L>(o, lattice, i, j);
    for (int k = 0; k < 6; ++k) L::store(jet[k] + i, j[k]);
  }
}

template <class L>
void addOctaveLanes(const OctaveTerms& o, const Lattice& lattice, int count, const State& s) {
  using D = typename L::D;
  const D one = L::set(1.0), two = L::set(2.0), minusTwo = L::set(-2.0);
  const D amplitude = L::set(o.amplitude), damping = L::set(o.damping);
  for (int i = 0; i < count; i += L::kDoubles) {
    D jet[6];
    octaveAt<L>(o, lattice, i, jet);
    const D aValue = amplitude * jet[0], aDdx = amplitude * jet[1], aDdz = amplitude * jet[2];
    const D aDxx = amplitude * jet[3], aDxz = amplitude * jet[4], aDzz = amplitude * jet[5];
    // t = roughness * (amplitude * octave): jet.h's product.
    const D r = L::load(s.roughness[0] + i), rx = L::load(s.roughness[1] + i), rz = L::load(s.roughness[2] + i);
    const D rxx = L::load(s.roughness[3] + i), rxz = L::load(s.roughness[4] + i), rzz = L::load(s.roughness[5] + i);
    const D t = r * aValue;
    const D tDdx = r * aDdx + aValue * rx;
    const D tDdz = r * aDdz + aValue * rz;
    const D tDxx = r * aDxx + aValue * rxx + two * rx * aDdx;
    const D tDxz = r * aDxz + aValue * rxz + rx * aDdz + rz * aDdx;
    const D tDzz = r * aDzz + aValue * rzz + two * rz * aDdz;
    // The damping: the slope and curve so far, the weight and its gradient, the height.
    const D sx = L::load(s.sx + i) + damping * tDdx, sz = L::load(s.sz + i) + damping * tDdz;
    const D cxx = L::load(s.cxx + i) + damping * tDxx, cxz = L::load(s.cxz + i) + damping * tDxz,
            czz = L::load(s.czz + i) + damping * tDzz;
    const D w = one / (one + sx * sx + sz * sz);
    const D dwdx = minusTwo * w * w * (cxx * sx + cxz * sz);
    const D dwdz = minusTwo * w * w * (cxz * sx + czz * sz);
    L::store(s.sx + i, sx);
    L::store(s.sz + i, sz);
    L::store(s.cxx + i, cxx);
    L::store(s.cxz + i, cxz);
    L::store(s.czz + i, czz);
    L::store(s.value + i, L::load(s.value + i) + t * w);
    L::store(s.ddx + i, L::load(s.ddx + i) + (tDdx * w + t * dwdx));
    L::store(s.ddz + i, L::load(s.ddz + i) + (tDdz * w + t * dwdz));
  }
}

template <class L>
constexpr Kernel kernelOf() {
  return {L::kDoubles, &octaveLanes<L>, &addOctaveLanes<L>};
}

}  // namespace
}  // namespace sky::continents_kernel
