// The continents kernel written once over a lane type L (simd_lanes_*.h: D with + - * /, L::load,
// L::store, L::set; where L::kLatticeInLanes, 32-bit integer lanes I of kInts points and floor,
// cells, doubles, shiftRight, lessThan, andNot for the lattice lookup), included by one file per
// instruction set. The code below is noise.h's latticeAxis, latticeHash and perlinNoiseJet,
// Continents::octave, and one pass of the detail loop of Continents::sample, term for term, so
// every lane gives the scalar path's bits.
#pragma once

#include "core/terrain/continents_kernel.h"
#include "core/terrain/erosion_kernel_lanes.h"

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

// noise.h's latticeHash of the corner (ix, iz), its low 3 bits as kGradX and kGradZ (1, -1, 1, -1,
// 1, -1, 0, 0 and 1, 1, -1, -1, 0, 0, 1, -1), as doubles: one integer lane per point.
template <class L>
void cornerGradient(typename L::I ix, typename L::I iz, typename L::I seedTerm, typename L::D* gx, typename L::D* gz) {
  using I = typename L::I;
  I h = ix * L::set(0x8da6b343u);
  h = h ^ iz * L::set(0xd8163841u);
  h = h ^ seedTerm;
  h = h ^ L::template shiftRight<16>(h);
  h = h * L::set(0x7feb352du);
  h = h ^ L::template shiftRight<15>(h);
  h = h * L::set(0x846ca68bu);
  h = h ^ L::template shiftRight<16>(h);
  const I g = h & L::set(7u), one = L::set(1u);
  const I below4 = L::lessThan(g, L::set(4u)), below6 = L::lessThan(g, L::set(6u));
  const I odd = g & one, second = L::template shiftRight<1>(g) & one;
  const I alternate = one - (odd + odd), pairs = one - (second + second);  // 1 - 2 (g & 1), 1 - 2 ((g >> 1) & 1)
  L::doubles(below6 & alternate, gx);
  L::doubles((below4 & pairs) | L::andNot(below6, alternate), gz);
}

template <class L>
void lookUpLanes(const LookUpTerms& o, const double* xs, const double* zs, int count, const LatticeOut& out) {
  using D = typename L::D;
  using I = typename L::I;
  constexpr int kGroup = L::kInts / L::kDoubles;  // D's per I
  const D fc = L::set(o.fc), fs = L::set(o.fs), shiftU = L::set(o.shiftU), shiftV = L::set(o.shiftV);
  const I seedTerm = L::set(o.seed * 0xcb1ab31fu), one = L::set(1u);
  for (int i = 0; i < count; i += L::kInts) {
    // octave(): u = fc x - fs z + shiftU, v = fs x + fc z + shiftV; latticeAxis: cell and offset.
    D cellU[kGroup], cellV[kGroup];
    for (int k = 0; k < kGroup; ++k) {
      const int at = i + k * L::kDoubles;
      const D x = L::load(xs + at), z = L::load(zs + at);
      const D u = fc * x - fs * z + shiftU, v = fs * x + fc * z + shiftV;
      cellU[k] = L::floor(u);
      cellV[k] = L::floor(v);
      L::store(out.tx + at, u - cellU[k]);
      L::store(out.tz + at, v - cellV[k]);
    }
    const I ix = L::cells(cellU), iz = L::cells(cellV);
    const I cornerX[4] = {ix, ix + one, ix, ix + one}, cornerZ[4] = {iz, iz, iz + one, iz + one};
    for (int corner = 0; corner < 4; ++corner) {
      D gx[kGroup], gz[kGroup];
      cornerGradient<L>(cornerX[corner], cornerZ[corner], seedTerm, gx, gz);
      for (int k = 0; k < kGroup; ++k) {
        L::store(out.gx[corner] + i + k * L::kDoubles, gx[k]);
        L::store(out.gz[corner] + i + k * L::kDoubles, gz[k]);
      }
    }
  }
}

template <class L>
constexpr Kernel kernelOf() {
  if constexpr (L::kLatticeInLanes) {
    return {L::kInts, &lookUpLanes<L>, &octaveLanes<L>, &addOctaveLanes<L>, &erosion_kernel::erodeLanes<L>, &erosion_kernel::blendLanes<L>,
            &erosion_kernel::onLatticeLanes<L>};
  } else {
    return {L::kDoubles, nullptr, &octaveLanes<L>, &addOctaveLanes<L>, &erosion_kernel::erodeLanes<L>, &erosion_kernel::blendLanes<L>,
            &erosion_kernel::onLatticeLanes<L>};
  }
}

}  // namespace
}  // namespace sky::continents_kernel
