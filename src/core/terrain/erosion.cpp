#include "core/terrain/erosion.h"

#include <algorithm>  // std::min, std::max
#include <cmath>      // std::floor, std::sqrt: exact or correctly rounded on every IEEE target

namespace sky {

namespace {

// ---- The filter's constants ------------------------------------------------------------------
constexpr double kFirstSpacing = 2000.0;  // metres between the coarsest gullies
// A gully's depth (half the height from its bed to the spurs beside it) is kDepth times its
// spacing times the land's slope (up to kSlopeCap): on a slope of 0.4 the 2 km gullies are 120 m
// deep, the 16 m ones 0.9 m.
constexpr double kDepth = 0.15, kSlopeCap = 0.8;
// Water runs where the slope is above kRunFrom (fully from kRunTo): flat ground, broad valley
// floors and summits keep their shape, where sediment would lie.
constexpr double kRunFrom = 0.03, kRunTo = 0.15;
// No gullies under the sea; they fade in over the first metres above it.
constexpr double kShoreFrom = 0.0, kShoreTo = 20.0;
// The phasor's blend is normalised softly, by |(c, s)|^2 + kSoft weights^2, so corners out of
// phase fade smoothly instead of dividing by zero.
constexpr double kSoft = 0.04;
// Sediment lies on ground flatter than kSedimentFlatTo (none from kSedimentSlopeTo), from
// kSedimentBelowFrom to kSedimentBelowTo metres below the land around it.
constexpr double kSedimentFlatTo = 0.03, kSedimentSlopeTo = 0.1, kSedimentBelowFrom = 20.0, kSedimentBelowTo = 150.0;
// What colourCrease divides by: each octave's depth on a typical slope.
constexpr double kTypicalSlope = 0.3;

// 0 below lo, 1 above hi, the quintic fade between.
double ramp(double v, double lo, double hi) {
  const double t = (v - lo) / (hi - lo);
  return t <= 0.0 ? 0.0 : t >= 1.0 ? 1.0 : fade(t);
}

// The stripes' profile, period 1 in t: 1 on the spur (t whole), -1 in the gully's bed (t half),
// 1 - 6q^2 + 4q^3 with q = 2 |t - round(t)| (a smoothstep each half period: C2, like a cosine
// within 3 %), and the same a quarter period on (the phasor's sine); `slope`, `sineSlope`: their
// derivatives in t.
double halfWave(double r, double& slope) {  // r in [-0.5, 0.5]
  const double q = r < 0.0 ? -2.0 * r : 2.0 * r;
  const double dq = 24.0 * q * (q - 1.0);
  slope = r < 0.0 ? -dq : dq;
  return 1.0 - q * q * (6.0 - 4.0 * q);
}
void wave(double t, double& value, double& slope, double& sine, double& sineSlope) {
  const double r = t - std::floor(t + 0.5);
  value = halfWave(r, slope);
  const double quarter = r - 0.25;
  sine = halfWave(quarter < -0.5 ? quarter + 1.0 : quarter, sineSlope);
}

// The simplex lattice's skew and unskew (as in 2D simplex noise): skewed (i, k) is world
// ((i - (i + k) kUnskew), (k - (i + k) kUnskew)) cells, neighbours 0.816 cells apart; a point lies
// in one triangle of three corners.
constexpr double kSkew = 0.36602540378443864676, kUnskew = 0.21132486540518711775;
// A corner's weight (kReach - d^2)^3 (d in cells) reaches 0.707 cells: a point sees its triangle's
// corners only, the nearest with a weight of at least 0.02.
constexpr double kReach = 0.5;
// Stripes (gullies) a cell spacing holds: more keeps each corner's stripes straight for longer,
// fewer lets them bend with the coarser gullies sooner.
constexpr double kStripesPerCell = 2.0;

}  // namespace

double Erosion::spacing(int j) { return std::ldexp(kFirstSpacing, -j); }

double Erosion::cellSize(int j) { return spacing(j) * kStripesPerCell; }

Erosion::Erosion(std::uint32_t seed) {
  double depth = kDepth * kFirstSpacing;
  for (int j = 0; j < kOctaves; ++j, depth *= 0.5) {
    Octave& o = octaves_[j];
    o.spacing = cellSize(j);
    o.inverse = 1.0 / o.spacing;
    o.phaseScale = o.inverse * kStripesPerCell;
    o.depth = depth;
    // Each octave's lattice is shifted by a fraction of its cell, so no two share their lines.
    const std::uint32_t s = octaveSeed(seed, 2000 + j);
    o.shiftX = static_cast<double>(latticeHash(s, 1, 0) >> 8) * 0x1p-24 * o.spacing;
    o.shiftZ = static_cast<double>(latticeHash(s, 0, 1) >> 8) * 0x1p-24 * o.spacing;
  }
}

// The skewed cell a world point falls in (the triangle's first corner).
void Erosion::skewedCell(int j, double x, double z, std::int64_t& i, std::int64_t& k) const {
  const Octave& o = octaves_[j];
  const double u = (x - o.shiftX) * o.inverse, v = (z - o.shiftZ) * o.inverse;
  const double s = (u + v) * kSkew;
  i = static_cast<std::int64_t>(std::floor(u + s));
  k = static_cast<std::int64_t>(std::floor(v + s));
}

void Erosion::prepare(double x0, double z0, double x1, double z1, int octaves, ErosionWindow* windows) const {
  octaves = std::min(std::max(octaves, 0), kOctaves);
  // From the finest octave out: each coarser one serves the points and the finer corners, which
  // lie within a cell of them.
  for (int j = octaves - 1; j >= 0; --j) {
    std::int64_t i0, k0, i1, k1;
    skewedCell(j, x0, z0, i0, k0);  // the skewed cells grow with x and z
    skewedCell(j, x1, z1, i1, k1);
    ErosionWindow& w = windows[j];
    w.firstX = i0;
    w.firstZ = k0;
    w.columns = static_cast<int>(i1 - i0 + 2);
    w.rows = static_cast<int>(k1 - k0 + 2);
    w.cells.assign(static_cast<std::size_t>(w.columns) * static_cast<std::size_t>(w.rows), ErosionCell{});
    const double reach = octaves_[j].spacing;
    x0 -= reach;
    z0 -= reach;
    x1 += reach;
    z1 += reach;
  }
}

const ErosionCell& Erosion::cell(const Continents& world, int j, ErosionWindow* windows, std::int64_t i,
                                 std::int64_t k) const {
  ErosionWindow& w = windows[j];
  ErosionCell& cell = w.cells[static_cast<std::size_t>(k - w.firstZ) * w.columns + static_cast<std::size_t>(i - w.firstX)];
  if (cell.ready) return cell;
  const Octave& o = octaves_[j];
  const double t = static_cast<double>(i + k) * kUnskew;
  cell.x = (static_cast<double>(i) - t) * o.spacing + o.shiftX;
  cell.z = (static_cast<double>(k) - t) * o.spacing + o.shiftZ;
  // The land's slope at the corner, and where water runs: down the land and the coarser gullies.
  const NoiseSample land = world.sample(cell.x, cell.z, steeringOctaves(j));
  double gx = land.ddx, gz = land.ddz;
  for (int c = 0; c < j; ++c) {
    const ErosionSample coarser = octaveAt(world, c, windows, cell.x, cell.z);
    gx += coarser.ddx;
    gz += coarser.ddz;
  }
  const double steer = std::sqrt(gx * gx + gz * gz);
  if (steer > 0.0) {
    cell.acrossX = -gz / steer;
    cell.acrossZ = gx / steer;
  }
  const double slope = std::sqrt(land.ddx * land.ddx + land.ddz * land.ddz);
  cell.land = land.value;
  cell.depth = o.depth * std::min(slope, kSlopeCap) * ramp(slope, kRunFrom, kRunTo) * ramp(land.value, kShoreFrom, kShoreTo);
  cell.ready = true;
  return cell;
}

ErosionSample Erosion::octaveAt(const Continents& world, int j, ErosionWindow* windows, double x, double z) const {
  const Octave& o = octaves_[j];
  std::int64_t i, k;
  skewedCell(j, x, z, i, k);
  const double u = (x - o.shiftX) * o.inverse, v = (z - o.shiftZ) * o.inverse;
  const double t = static_cast<double>(i + k) * kUnskew;
  const double u0 = u - (static_cast<double>(i) - t), v0 = v - (static_cast<double>(k) - t);
  const bool lower = u0 > v0;  // the triangle's middle corner: (1, 0) below the diagonal, else (0, 1)
  const std::int64_t ci[3] = {i, i + (lower ? 1 : 0), i + 1}, ck[3] = {k, k + (lower ? 0 : 1), k + 1};
  const double du[3] = {u0, u0 - (lower ? 1.0 : 0.0) + kUnskew, u0 - 1.0 + 2.0 * kUnskew};
  const double dv[3] = {v0, v0 - (lower ? 0.0 : 1.0) + kUnskew, v0 - 1.0 + 2.0 * kUnskew};
  // The corners a point sees, each weighted by (kReach - d^2)^3 (with its gradient in x and z),
  // and the depth's weighted sum: where it is 0 (flat ground, the sea) the octave is 0.
  const ErosionCell* corner[3] = {nullptr, nullptr, nullptr};
  double weight[3], weightX[3], weightZ[3];
  double a = 0.0, ax = 0.0, az = 0.0, weights = 0.0, wx = 0.0, wz = 0.0, land = 0.0;
  for (int m = 0; m < 3; ++m) {
    const double f = kReach - du[m] * du[m] - dv[m] * dv[m];
    if (f <= 0.0) continue;
    corner[m] = &cell(world, j, windows, ci[m], ck[m]);
    const double slope = -6.0 * f * f * o.inverse;
    weight[m] = f * f * f;
    weightX[m] = slope * du[m];
    weightZ[m] = slope * dv[m];
    land += weight[m] * corner[m]->land;
    a += weight[m] * corner[m]->depth;
    ax += weightX[m] * corner[m]->depth;
    az += weightZ[m] * corner[m]->depth;
    weights += weight[m];
    wx += weightX[m];
    wz += weightZ[m];
  }
  if (a == 0.0) return {0.0, 0.0, 0.0, land / weights};
  // Each corner's stripes as a phasor (c, s), with their gradients.
  double c = 0.0, cx = 0.0, cz = 0.0, s = 0.0, sx = 0.0, sz = 0.0;
  for (int m = 0; m < 3; ++m) {
    if (corner[m] == nullptr) continue;
    const ErosionCell& e = *corner[m];
    const double phase = (du[m] * e.acrossX + dv[m] * e.acrossZ) * kStripesPerCell;
    double cw, cd, sw, sd;
    wave(phase, cw, cd, sw, sd);
    const double px = e.acrossX * o.phaseScale, pz = e.acrossZ * o.phaseScale;
    c += weight[m] * cw;
    cx += weightX[m] * cw + weight[m] * cd * px;
    cz += weightZ[m] * cw + weight[m] * cd * pz;
    s += weight[m] * sw;
    sx += weightX[m] * sw + weight[m] * sd * px;
    sz += weightZ[m] * sw + weight[m] * sd * pz;
  }
  // The depth's weighted mean; stripe = c / sqrt(c^2 + s^2 + kSoft weights^2), so the phasor's
  // length (and the weights' scale) drop out.
  const double perWeight = 1.0 / weights;
  const double depth = a * perWeight;
  const double depthX = (ax - depth * wx) * perWeight, depthZ = (az - depth * wz) * perWeight;
  const double r2 = c * c + s * s + kSoft * weights * weights;
  const double perR = 1.0 / std::sqrt(r2);
  const double stripe = c * perR;
  const double k3 = stripe * perR;
  const double stripeX = (cx - k3 * (c * cx + s * sx + kSoft * weights * wx)) * perR;
  const double stripeZ = (cz - k3 * (c * cz + s * sz + kSoft * weights * wz)) * perR;
  // The cross-section: 1 - 2 sqrt((1 - stripe) / 2), which is 1 - 2 |sin(phase / 2)| for a
  // cosine: a sharp spur between rounded gully beds (stripe stays below 1: no division by zero).
  const double root = std::sqrt((1.0 - stripe) * 0.5);
  const double profile = 1.0 - 2.0 * root;
  const double perTwoRoots = 0.5 / root;
  ErosionSample out;
  out.value = depth * profile;
  out.ddx = depthX * profile + depth * (stripeX * perTwoRoots);
  out.ddz = depthZ * profile + depth * (stripeZ * perTwoRoots);
  out.surroundings = land * perWeight;
  return out;
}

double Erosion::colourSediment(double height, double slope, double surroundings) {
  return ramp(surroundings - height, kSedimentBelowFrom, kSedimentBelowTo) * (1.0 - ramp(slope, kSedimentFlatTo, kSedimentSlopeTo));
}

double Erosion::colourCrease(double sum, int octaves) {
  double deepest = 0.0, depth = kDepth * kFirstSpacing * kTypicalSlope;
  for (int j = 0; j < octaves; ++j, depth *= 0.5) deepest += depth;
  if (deepest <= 0.0) return 0.0;
  const double v = sum / deepest;
  return v < -1.0 ? -1.0 : v > 1.0 ? 1.0 : v;
}

NoiseSample Erosion::sample(const Continents& world, double x, double z, int detailOctaves, NoiseSample* partials,
                            double* crease, int creaseDetailOctaves) const {
  detailOctaves = std::min(std::max(detailOctaves, 0), Continents::kDetailOctaves);
  NoiseSample land[Continents::kDetailOctaves + 1];
  const NoiseSample top = world.sample(x, z, detailOctaves, land);
  const int octaves = octavesFor(detailOctaves);
  ErosionWindow windows[kOctaves];
  prepare(x, z, x, z, octaves, windows);
  ErosionSample e[kOctaves];
  for (int j = 0; j < octaves; ++j) e[j] = octaveAt(world, j, windows, x, z);
  // A height with d detail octaves: the land's, then its erosion octaves, in order.
  const auto eroded = [&](const NoiseSample& base, int d) {
    NoiseSample out = base;
    for (int j = 0; j < octavesFor(d); ++j) {
      out.value += e[j].value;
      out.ddx += e[j].ddx;
      out.ddz += e[j].ddz;
    }
    return out;
  };
  if (partials != nullptr) {
    for (int d = 0; d <= Continents::kDetailOctaves; ++d) partials[d] = eroded(land[d], std::min(d, detailOctaves));
  }
  if (crease != nullptr) {
    const int creaseOctaves = octavesFor(std::min(creaseDetailOctaves, detailOctaves));
    double sum = 0.0;
    for (int j = 0; j < creaseOctaves; ++j) sum += e[j].value;
    *crease = colourCrease(sum, creaseOctaves);
  }
  return eroded(top, detailOctaves);
}

}  // namespace sky
