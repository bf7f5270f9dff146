// The erosion octave written once over a lane type L (simd_lanes_*.h: D with + - * /, L::load,
// L::store, L::set, L::floor, L::sqrt, L::abs, L::max, L::corners; masks from L::less and L::equal,
// L::select and L::indices), included by continents_kernel_lanes.h for each instruction set. Every lane takes
// the same IEEE operations in the same order, so every path gives the scalar one's bits; a corner
// out of reach weighs exactly 0 (its terms add zeros) instead of being skipped, and a point with no
// depth around it is 0 by a select, as erosion.h describes the filter.
#pragma once

#include <cstdint>

#include "core/terrain/erosion_kernel.h"

namespace sky::erosion_kernel {
namespace {

// The stripes' phasor, period 1 in t, with r = t - round(t) and q = 2 |r|: the cosine's stand-in
// 1 - 6q^2 + 4q^3 (1 on the spur, t whole; -1 in the gully's bed, t half; a smoothstep each half
// period: C2, like a cosine within 3 %) and the sine's 8 r (1 - q) (a parabola each half period,
// like a sine within 6 %), with their derivatives in t: -48 r (1 - q) and 8 - 16 q.
template <class L>
void wave(typename L::D t, typename L::D& value, typename L::D& slope, typename L::D& sine, typename L::D& sineSlope) {
  using D = typename L::D;
  const D half = L::set(0.5), one = L::set(1.0), two = L::set(2.0), four = L::set(4.0), six = L::set(6.0),
          eight = L::set(8.0), sixteen = L::set(16.0), minusFortyEight = L::set(-48.0);
  const D r = t - L::floor(t + half);
  const D q = L::abs(two * r);
  const D rest = r * (one - q);
  value = one - q * q * (six - four * q);
  slope = minusFortyEight * rest;
  sine = eight * rest;
  sineSlope = eight - sixteen * q;
}

template <class L, bool kSurroundings>
void erodeOctave(const Terms& o, const double* xs, const double* zs, int count, const Out& out) {
  using D = typename L::D;
  constexpr int kLanes = L::kDoubles;
  const D zero = L::set(0.0), one = L::set(1.0), half = L::set(0.5), two = L::set(2.0), minusSix = L::set(-6.0);
  const D skew = L::set(kSkew), unskew = L::set(kUnskew), twoUnskew = L::set(2.0 * kUnskew), reach = L::set(kReach);
  const D stripes = L::set(kStripesPerCell), soft = L::set(kSoft);
  const D shiftX = L::set(o.shiftX), shiftZ = L::set(o.shiftZ), inverse = L::set(o.inverse), phaseScale = L::set(o.phaseScale);
  const D firstX = L::set(o.firstX), firstZ = L::set(o.firstZ), columns = L::set(o.columns), diagonal = L::set(o.columns + 1.0);
  // Two passes over chunks of points: the corners' sums, then the normalisation (its square roots
  // and divisions in a short loop, whose iterations overlap).
  constexpr int kChunk = 64;
  enum Sum { kA, kAx, kAz, kWeights, kWx, kWz, kLand, kC, kCx, kCz, kS, kSx, kSz, kSums };
  double sums[kSums][kChunk];
  for (int chunk = 0; chunk < count; chunk += kChunk) {
    const int end = count - chunk < kChunk ? count - chunk : kChunk;
    for (int p = 0; p < end; p += kLanes) {
      const int i = chunk + p;
      // The skewed cell (the triangle's first corner) and the point's offsets from its three corners.
      const D u = (L::load(xs + i) - shiftX) * inverse, v = (L::load(zs + i) - shiftZ) * inverse;
      const D s = (u + v) * skew;
      const D ci = L::floor(u + s), ck = L::floor(v + s);
      const D t = (ci + ck) * unskew;
      const D u0 = u - (ci - t), v0 = v - (ck - t);
      const auto lower = L::less(v0, u0);  // the middle corner: (1, 0) below the diagonal, else (0, 1)
      const D du[3] = {u0, u0 - L::select(lower, one, zero) + unskew, u0 - one + twoUnskew};
      const D dv[3] = {v0, v0 - L::select(lower, zero, one) + unskew, v0 - one + twoUnskew};
      const D first = (ck - firstZ) * columns + (ci - firstX);
      std::int32_t index[3][kLanes];
      L::indices(first, index[0]);
      L::indices(first + L::select(lower, one, columns), index[1]);
      L::indices(first + diagonal, index[2]);
      // Each corner weighted by (kReach - d^2)^3, 0 out of reach (with its gradient in x and z),
      // and the depth's weighted sum; each corner's stripes as a phasor (c, s), with their gradients.
      D a = zero, ax = zero, az = zero, weights = zero, wx = zero, wz = zero, land = zero;
      D c = zero, cx = zero, cz = zero, sn = zero, sx = zero, sz = zero;
      for (int m = 0; m < 3; ++m) {
        D acrossX, acrossZ, depth, height;
        L::corners(o.corners, index[m], acrossX, acrossZ, depth, height);
        const D f0 = reach - du[m] * du[m] - dv[m] * dv[m];
        const D f = L::max(f0, zero);
        const D slope = minusSix * f * f * inverse;
        const D weight = f * f * f, weightX = slope * du[m], weightZ = slope * dv[m];
        if (kSurroundings) land = land + weight * height;
        a = a + weight * depth;
        ax = ax + weightX * depth;
        az = az + weightZ * depth;
        weights = weights + weight;
        wx = wx + weightX;
        wz = wz + weightZ;
        const D phase = (du[m] * acrossX + dv[m] * acrossZ) * stripes;
        D cw, cd, sw, sd;
        wave<L>(phase, cw, cd, sw, sd);
        const D px = acrossX * phaseScale, pz = acrossZ * phaseScale;
        c = c + weight * cw;
        cx = cx + (weightX * cw + weight * cd * px);
        cz = cz + (weightZ * cw + weight * cd * pz);
        sn = sn + weight * sw;
        sx = sx + (weightX * sw + weight * sd * px);
        sz = sz + (weightZ * sw + weight * sd * pz);
      }
      const D values[kSums] = {a, ax, az, weights, wx, wz, land, c, cx, cz, sn, sx, sz};
      for (int k = 0; k < kSums; ++k) L::store(sums[k] + p, values[k]);
    }
    for (int p = 0; p < end; p += kLanes) {
      const int i = chunk + p;
      const D a = L::load(sums[kA] + p), ax = L::load(sums[kAx] + p), az = L::load(sums[kAz] + p);
      const D weights = L::load(sums[kWeights] + p), wx = L::load(sums[kWx] + p), wz = L::load(sums[kWz] + p);
      const D c = L::load(sums[kC] + p), cx = L::load(sums[kCx] + p), cz = L::load(sums[kCz] + p);
      const D sn = L::load(sums[kS] + p), sx = L::load(sums[kSx] + p), sz = L::load(sums[kSz] + p);
      // The depth's weighted mean; stripe = c / sqrt(c^2 + s^2 + kSoft weights^2), so the phasor's
      // length (and the weights' scale) drop out.
      const D perWeight = one / weights;
      const D mean = a * perWeight;
      const D meanX = (ax - mean * wx) * perWeight, meanZ = (az - mean * wz) * perWeight;
      const D r2 = c * c + sn * sn + soft * weights * weights;
      const D perR = one / L::sqrt(r2);
      const D stripe = c * perR;
      const D k3 = stripe * perR;
      const D stripeX = (cx - k3 * (c * cx + sn * sx + soft * weights * wx)) * perR;
      const D stripeZ = (cz - k3 * (c * cz + sn * sz + soft * weights * wz)) * perR;
      // The cross-section: 1 - 2 sqrt((1 - stripe) / 2), which is 1 - 2 |sin(phase / 2)| for a
      // cosine: a sharp spur between rounded gully beds.
      const D root = L::sqrt((one - stripe) * half);
      const D profile = one - two * root;
      const D perTwoRoots = half / root;
      // No depth around the point (flat ground, the sea): the octave is 0 there.
      const auto flat = L::equal(a, zero);
      L::store(out.value + i, L::select(flat, zero, mean * profile));
      L::store(out.ddx + i, L::select(flat, zero, meanX * profile + mean * (stripeX * perTwoRoots)));
      L::store(out.ddz + i, L::select(flat, zero, meanZ * profile + mean * (stripeZ * perTwoRoots)));
      if (kSurroundings) {
        const D land = L::load(sums[kLand] + p);
        L::store(out.surroundings + i, L::select(flat, land / weights, land * perWeight));
      }
    }
  }
}

// A row's octave to its targets (Rows): lanes i.. of value, ddx and ddz, `live` of them (the
// rest are the padding past the row's end, not written).
template <class L>
void putRow(const Rows& to, int i, int live, typename L::D value, typename L::D ddx, typename L::D ddz) {
  using D = typename L::D;
  const D parts[3] = {value, ddx, ddz};
  double* const* rows[3] = {to.value, to.ddx, to.ddz};
  if (live == L::kDoubles) {
    for (int k = 0; k < to.count; ++k) {
      for (int p = 0; p < 3; ++p) {
        double* out = rows[p][k];
        if (out == nullptr) continue;
        L::store(out + i, to.add ? L::load(out + i) + parts[p] : parts[p]);
      }
    }
    return;
  }
  double lanes[3][L::kDoubles];
  for (int p = 0; p < 3; ++p) L::store(lanes[p], parts[p]);
  for (int k = 0; k < to.count; ++k) {
    for (int p = 0; p < 3; ++p) {
      double* out = rows[p][k];
      if (out == nullptr) continue;
      for (int m = 0; m < live; ++m) out[i + m] = to.add ? out[i + m] + lanes[p][m] : lanes[p][m];
    }
  }
}

// Erosion::octaveOnGrid's row of `count` points: each point's two columns (a and a + 1) blended
// along x, or on its column (t = 0) that column's terms, to `to`; the Blend's arrays padded to
// whole lanes.
template <class L>
void blendLanes(const Blend& b, int count, const Rows& to) {
  using D = typename L::D;
  const D zero = L::set(0.0), h = L::set(b.h), perH = L::set(b.perH);
  for (int i = 0; i < count; i += L::kDoubles) {
    D lv, lvz, lgx, lgxz, rv, rvz, rgx, rgxz;
    L::corners(b.columns, b.cell + i, lv, lvz, lgx, lgxz);
    L::corners(b.columns + 4, b.cell + i, rv, rvz, rgx, rgxz);
    const D a0 = L::load(b.weight[0] + i), a1 = L::load(b.weight[1] + i), b0 = L::load(b.weight[2] + i), b1 = L::load(b.weight[3] + i);
    const D da0 = L::load(b.weight[4] + i), da1 = L::load(b.weight[5] + i), db0 = L::load(b.weight[6] + i), db1 = L::load(b.weight[7] + i);
    const auto onColumn = L::equal(L::load(b.place + i), zero);
    putRow<L>(to, i, count - i < L::kDoubles ? count - i : L::kDoubles,
              L::select(onColumn, lv, lv * a0 + rv * a1 + h * (lgx * b0 + rgx * b1)),
              L::select(onColumn, lgx, (lv * da0 + rv * da1) * perH + (lgx * db0 + rgx * db1)),
              L::select(onColumn, lvz, lvz * a0 + rvz * a1 + h * (lgxz * b0 + rgxz * b1)));
  }
}

// A row whose points are all lattice points, in order: their values and gradients to `to`.
template <class L>
void onLatticeLanes(const double* value, const double* ddx, const double* ddz, int count, const Rows& to) {
  int i = 0;
  for (; i + L::kDoubles <= count; i += L::kDoubles) putRow<L>(to, i, L::kDoubles, L::load(value + i), L::load(ddx + i), L::load(ddz + i));
  if (i == count) return;
  // The row's last points, fewer than a lane's: loaded from a copy (the row may end its array).
  double rest[3][L::kDoubles] = {};
  for (int m = 0; i + m < count; ++m) rest[0][m] = value[i + m], rest[1][m] = ddx[i + m], rest[2][m] = ddz[i + m];
  putRow<L>(to, i, count - i, L::load(rest[0]), L::load(rest[1]), L::load(rest[2]));
}

template <class L>
void erodeLanes(const Terms& o, const double* xs, const double* zs, int count, const Out& out) {
  if (out.surroundings != nullptr) {
    erodeOctave<L, true>(o, xs, zs, count, out);
  } else {
    erodeOctave<L, false>(o, xs, zs, count, out);
  }
}

}  // namespace
}  // namespace sky::erosion_kernel
