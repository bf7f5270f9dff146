#include "core/terrain/erosion.h"

#include <algorithm>  // std::min, std::max
#include <cmath>      // std::floor, std::sqrt: exact or correctly rounded on every IEEE target
#include <memory>     // std::unique_ptr

#include "core/terrain/continents_kernel.h"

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

// A corner is within a point's reach where d^2 < kReach (cells): below kReachCells of a cell, with
// room for the rounding of the skew.
constexpr double kReachCells = 0.7072;

using erosion_kernel::kUnskew;
using erosion_kernel::kSkew;
using erosion_kernel::kStripesPerCell;

// The distance from (x, z) to the rectangle [x0, x1] x [z0, z1], squared.
double distanceSquared(double x, double z, double x0, double z0, double x1, double z1) {
  const double dx = x < x0 ? x0 - x : x > x1 ? x - x1 : 0.0, dz = z < z0 ? z0 - z : z > z1 ? z - z1 : 0.0;
  return dx * dx + dz * dz;
}

}  // namespace

double Erosion::spacing(int j) { return std::ldexp(kFirstSpacing, -j); }

double Erosion::cellSize(int j) { return spacing(j) * kStripesPerCell; }

Erosion::Erosion(std::uint32_t seed) : seed_(seed) {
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

int Erosion::lanes(SimdPath path) { return continents_kernel::kernelFor(path).lanes; }

erosion_kernel::Terms Erosion::terms(int j, const ErosionWindow& w) const {
  const Octave& o = octaves_[j];
  return {o.shiftX,
          o.shiftZ,
          o.inverse,
          o.phaseScale,
          static_cast<double>(w.firstX),
          static_cast<double>(w.firstZ),
          static_cast<double>(w.columns),
          w.corners.data()};
}

void Erosion::prepare(const Continents& world, double x0, double z0, double x1, double z1, int octaves, ErosionWindow* windows,
                      ContinentsBlock& block, SimdPath path, ErosionCorners* memo) const {
  octaves = std::min(std::max(octaves, 0), kOctaves);
  if (memo != nullptr && (memo->owner_ != this || memo->ownerSeed_ != seed_ || memo->world_ != &world ||
                          memo->worldSeed_ != world.seed() || memo->size() > ErosionCorners::kMaxCorners)) {
    memo->clear();
    memo->owner_ = this;
    memo->ownerSeed_ = seed_;
    memo->world_ = &world;
    memo->worldSeed_ = world.seed();
  }
  // Octave j serves the region's points and the finer octaves' corners (each a corner's reach
  // from the points it serves): it needs the corners within `reach[j]` of the region.
  double reach[kOctaves];
  double finer = 0.0;
  for (int j = octaves - 1; j >= 0; --j) {
    reach[j] = finer + kReachCells * octaves_[j].spacing;
    finer = reach[j];
  }
  const continents_kernel::Kernel& kernel = continents_kernel::kernelFor(path);
  const int kept[2] = {0, 0};
  int pending[ContinentsBlock::kPoints];
  std::int64_t pendingI[ContinentsBlock::kPoints], pendingK[ContinentsBlock::kPoints];
  double value[ContinentsBlock::kPoints], ddx[ContinentsBlock::kPoints], ddz[ContinentsBlock::kPoints];
  for (int j = 0; j < octaves; ++j) {
    const Octave& o = octaves_[j];
    const double r = reach[j];
    std::int64_t i0, k0, i1, k1;
    skewedCell(j, x0 - r, z0 - r, i0, k0);  // the skewed cells grow with x and z
    skewedCell(j, x1 + r, z1 + r, i1, k1);
    ErosionWindow& w = windows[j];
    w.firstX = i0;
    w.firstZ = k0;
    w.columns = static_cast<int>(i1 - i0 + 2);
    w.rows = static_cast<int>(k1 - k0 + 2);
    w.corners.assign(static_cast<std::size_t>(w.columns) * static_cast<std::size_t>(w.rows) * 4, 0.0);
    // The corners in reach, a block at a time: where water runs there (down the land and the
    // coarser gullies) and how deep the gullies are (from the land's own slope).
    const auto compute = [&](int count) {
      block.count = count;
      world.sampleBlock(block, steeringOctaves(j), kept, path);
      const int padded = (count + kernel.lanes - 1) / kernel.lanes * kernel.lanes;  // sampleBlock padded x and z
      double gx[ContinentsBlock::kPoints], gz[ContinentsBlock::kPoints];
      for (int m = 0; m < count; ++m) {
        gx[m] = block.ddx[m];
        gz[m] = block.ddz[m];
      }
      for (int c = 0; c < j; ++c) {
        kernel.erode(terms(c, windows[c]), block.x, block.z, padded, {value, ddx, ddz, nullptr});
        for (int m = 0; m < count; ++m) {
          gx[m] += ddx[m];
          gz[m] += ddz[m];
        }
      }
      for (int m = 0; m < count; ++m) {
        double* corner = w.corners.data() + 4 * static_cast<std::size_t>(pending[m]);
        const double steer = std::sqrt(gx[m] * gx[m] + gz[m] * gz[m]);
        corner[0] = steer > 0.0 ? -gz[m] / steer : 1.0;
        corner[1] = steer > 0.0 ? gx[m] / steer : 0.0;
        const double landX = block.ddx[m], landZ = block.ddz[m], land = block.value[m];
        const double slope = std::sqrt(landX * landX + landZ * landZ);
        corner[2] = o.depth * std::min(slope, kSlopeCap) * ramp(slope, kRunFrom, kRunTo) * ramp(land, kShoreFrom, kShoreTo);
        corner[3] = land;
        if (memo != nullptr) memo->corners_[{pendingI[m], pendingK[m], j}] = {corner[0], corner[1], corner[2], corner[3]};
      }
    };
    int count = 0;
    for (int row = 0; row < w.rows; ++row) {
      for (int column = 0; column < w.columns; ++column) {
        const std::int64_t i = w.firstX + column, k = w.firstZ + row;
        const double t = static_cast<double>(i + k) * kUnskew;
        const double x = (static_cast<double>(i) - t) * o.spacing + o.shiftX;
        const double z = (static_cast<double>(k) - t) * o.spacing + o.shiftZ;
        if (distanceSquared(x, z, x0, z0, x1, z1) > r * r) continue;
        const std::size_t at = static_cast<std::size_t>(row) * static_cast<std::size_t>(w.columns) + static_cast<std::size_t>(column);
        if (memo != nullptr) {
          const auto known = memo->corners_.find({i, k, j});
          if (known != memo->corners_.end()) {
            std::copy(known->second.begin(), known->second.end(), w.corners.begin() + static_cast<std::ptrdiff_t>(4 * at));
            continue;
          }
        }
        pendingI[count] = i;
        pendingK[count] = k;
        block.x[count] = x;
        block.z[count] = z;
        pending[count] = static_cast<int>(at);
        if (++count == ContinentsBlock::kPoints) {
          compute(count);
          count = 0;
        }
      }
    }
    if (count > 0) compute(count);
  }
}

void Erosion::octave(int j, const ErosionWindow* windows, const double* x, const double* z, int count, const erosion_kernel::Out& out,
                     SimdPath path) const {
  continents_kernel::kernelFor(path).erode(terms(j, windows[j]), x, z, count, out);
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
                            double* crease, int creaseDetailOctaves, SimdPath path) const {
  detailOctaves = std::min(std::max(detailOctaves, 0), Continents::kDetailOctaves);
  NoiseSample land[Continents::kDetailOctaves + 1];
  const NoiseSample top = world.sample(x, z, detailOctaves, land);
  const int octaves = octavesFor(detailOctaves);
  // The corners, their memo and the continents' block are this thread's, kept from one point to
  // the next.
  struct Scratch {
    ErosionWindow windows[kOctaves];
    ContinentsBlock block;
    ErosionCorners memo;
  };
  thread_local std::unique_ptr<Scratch> scratch;
  if (scratch == nullptr) scratch = std::make_unique<Scratch>();
  prepare(world, x, z, x, z, octaves, scratch->windows, scratch->block, path, &scratch->memo);
  struct Share {
    double value = 0.0, ddx = 0.0, ddz = 0.0;
  } e[kOctaves];
  const int n = lanes(path);
  for (int j = 0; j < octaves; ++j) {
    double xs[8], zs[8], value[8], ddx[8], ddz[8];
    for (int m = 0; m < n; ++m) {
      xs[m] = x;
      zs[m] = z;
    }
    octave(j, scratch->windows, xs, zs, n, {value, ddx, ddz, nullptr}, path);
    e[j] = {value[0], ddx[0], ddz[0]};
  }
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
