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

// The distance from (x, z) to a region, squared.
double distanceSquared(double x, double z, const ErosionRegion& r) {
  const double dx = x < r.x0 ? r.x0 - x : x > r.x1 ? x - r.x1 : 0.0, dz = z < r.z0 ? r.z0 - z : z > r.z1 ? z - r.z1 : 0.0;
  return dx * dx + dz * dz;
}

// The coarsest octave's lattice spacing, metres (the grid of level 7, whose finest octave is 0).
constexpr double kFirstLattice = 512.0;

// The cubic Hermite weights at t in [0, 1] of a segment's two ends' values (a0, a1) and slopes
// times its length (b0, b1), and their derivatives in t (da0, da1, db0, db1).
struct Basis {
  double a0, a1, b0, b1, da0, da1, db0, db1;
};
Basis hermite(double t) {
  const double m = 1.0 - t, t2 = t * t, s = t2 * (3.0 - 2.0 * t);
  return {1.0 - s, s, t * m * m, t2 * (t - 1.0), 6.0 * t * (t - 1.0), 6.0 * t * m, m * (1.0 - 3.0 * t), t * (3.0 * t - 2.0)};
}

// A lattice column's terms at a point's row, blended along z from its points at rows b (`at0`) and
// b + 1 (`at1`), `t` of the way: the value, its z derivative, the x derivative, and that's z
// derivative. On the row itself (t = 0) they are the point's own: what the blend gives there, but
// for the sign of a zero.
struct ColumnTerms {
  double v, vz, gx, gxz;
};
void store(const ColumnTerms& c, double* p) {
  p[0] = c.v;
  p[1] = c.vz;
  p[2] = c.gx;
  p[3] = c.gxz;
}
inline ColumnTerms columnTerms(const ErosionGrid::Lattice& l, std::size_t at0, std::size_t at1, double t, const Basis& bz, double h,
                               double perH) {
  const double *v = l.value.data(), *gx = l.ddx.data(), *gz = l.ddz.data();
  if (t == 0.0) return {v[at0], gz[at0], gx[at0], 0.0};
  return {v[at0] * bz.a0 + v[at1] * bz.a1 + h * (gz[at0] * bz.b0 + gz[at1] * bz.b1),
          (v[at0] * bz.da0 + v[at1] * bz.da1) * perH + (gz[at0] * bz.db0 + gz[at1] * bz.db1), gx[at0] * bz.a0 + gx[at1] * bz.a1,
          (gx[at0] * bz.da0 + gx[at1] * bz.da1) * perH};
}
// A coordinate's lattice cell (floor) and its place in it, exactly: perH is a power of two.
void latticeAxis(double x, double perH, std::int64_t& cell, double& t) {
  const double u = x * perH, f = std::floor(u);
  cell = static_cast<std::int64_t>(f);
  t = u - f;
}

}  // namespace

double Erosion::spacing(int j) { return std::ldexp(kFirstSpacing, -j); }

double Erosion::latticeSpacing(int j) { return std::ldexp(kFirstLattice, -j); }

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

void Erosion::prepare(const Continents& world, const ErosionRegion* regions, int octaves, ErosionWindow* windows, ContinentsBlock& block,
                      SimdPath path, ErosionCorners* memo, int first) const {
  octaves = std::min(std::max(octaves, 0), kOctaves);
  if (memo != nullptr && memo->slots_.empty()) memo->slots_.resize(ErosionCorners::kSlots);
  if (memo != nullptr && !(memo->owner_ == identity(world))) {
    memo->clear();
    memo->owner_ = identity(world);
  }
  // Octave j serves its region's points and the finer octaves' corners (each a corner's reach
  // from the points it serves, in the finer regions, which its region holds): it needs the
  // corners within `reach[j]` of its region.
  double reach[kOctaves];
  double finer = 0.0;
  for (int j = octaves - 1; j >= 0; --j) {
    reach[j] = finer + kReachCells * octaves_[j].spacing;
    finer = reach[j];
  }
  const continents_kernel::Kernel& kernel = continents_kernel::kernelFor(path);
  int pending[ContinentsBlock::kPoints];
  std::int64_t pendingI[ContinentsBlock::kPoints], pendingK[ContinentsBlock::kPoints];
  double value[ContinentsBlock::kPoints], ddx[ContinentsBlock::kPoints], ddz[ContinentsBlock::kPoints];
  for (int j = std::max(first, 0); j < octaves; ++j) {
    const Octave& o = octaves_[j];
    const ErosionRegion& region = regions[j];
    const double r = reach[j];
    std::int64_t i0, k0, i1, k1;
    skewedCell(j, region.x0 - r, region.z0 - r, i0, k0);  // the skewed cells grow with x and z
    skewedCell(j, region.x1 + r, region.z1 + r, i1, k1);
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
      world.sampleBlock(block, steeringOctaves(j), nullptr, path, false);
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
        if (memo != nullptr) {
          ErosionCorners::Slot& slot = memo->slots_[ErosionCorners::slotOf(pendingI[m], pendingK[m], j)];
          slot.i = pendingI[m];
          slot.k = pendingK[m];
          slot.octave = static_cast<std::uint32_t>(j);
          slot.generation = memo->generation_;
          std::copy(corner, corner + 4, slot.corner);
        }
      }
    };
    int count = 0;
    for (int row = 0; row < w.rows; ++row) {
      for (int column = 0; column < w.columns; ++column) {
        const std::int64_t i = w.firstX + column, k = w.firstZ + row;
        const double t = static_cast<double>(i + k) * kUnskew;
        const double x = (static_cast<double>(i) - t) * o.spacing + o.shiftX;
        const double z = (static_cast<double>(k) - t) * o.spacing + o.shiftZ;
        if (distanceSquared(x, z, region) > r * r) continue;
        const std::size_t at = static_cast<std::size_t>(row) * static_cast<std::size_t>(w.columns) + static_cast<std::size_t>(column);
        if (memo != nullptr) {
          const ErosionCorners::Slot& slot = memo->slots_[ErosionCorners::slotOf(i, k, j)];
          if (slot.generation == memo->generation_ && slot.i == i && slot.k == k && slot.octave == static_cast<std::uint32_t>(j)) {
            std::copy(slot.corner, slot.corner + 4, w.corners.begin() + static_cast<std::ptrdiff_t>(4 * at));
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

void Erosion::filter(int j, const ErosionWindow* windows, const double* x, const double* z, int count, const erosion_kernel::Out& out,
                     SimdPath path) const {
  continents_kernel::kernelFor(path).erode(terms(j, windows[j]), x, z, count, out);
}

void Erosion::prepareGrid(const Continents& world, double x0, double z0, double step, int n, int octaves, ErosionGrid& grid,
                          ContinentsBlock& block, SimdPath path, ErosionCorners* memo) const {
  octaves = std::min(std::max(octaves, 0), kOctaves);
  const bool same = grid.owner == identity(world) && grid.octaves == octaves;
  grid.x0 = x0;
  grid.z0 = z0;
  grid.step = step;
  grid.n = n;
  grid.octaves = octaves;
  grid.path = path;
  grid.owner = identity(world);
  int keep = same ? octaves : 0;  // the coarse octaves whose lattice points are the ones before
  // Each octave's lattice points around the grid: from the cell of its first point to the one past
  // the cell of its last (a point blends its cell's four), or to the last's own where it lies on
  // the lattice (t = 0: it blends nothing past it).
  const double x1 = x0 + (n - 1) * step, z1 = z0 + (n - 1) * step;  // as the points are formed below
  ErosionRegion regions[kOctaves];
  for (int j = 0; j < octaves; ++j) {
    const double h = latticeSpacing(j), perH = 1.0 / h;
    std::int64_t a0, b0, a1, b1;
    double t, tx1, tz1;
    latticeAxis(x0, perH, a0, t);
    latticeAxis(z0, perH, b0, t);
    latticeAxis(x1, perH, a1, tx1);
    latticeAxis(z1, perH, b1, tz1);
    if (tx1 != 0.0) ++a1;
    if (tz1 != 0.0) ++b1;
    ErosionGrid::Lattice& l = grid.lattice[j];
    const int columns = static_cast<int>(a1 - a0 + 1), rows = static_cast<int>(b1 - b0 + 1);
    if (j < keep && (l.firstX != a0 || l.firstZ != b0 || l.columns != columns || l.rows != rows)) keep = j;
    l.firstX = a0;
    l.firstZ = b0;
    l.columns = columns;
    l.rows = rows;
    regions[j] = {static_cast<double>(a0) * h, static_cast<double>(b0) * h, static_cast<double>(a1) * h, static_cast<double>(b1) * h};
  }
  prepare(world, regions, octaves, grid.windows, block, path, memo, keep);
  // The filter at every lattice point, in whole lanes (the padding repeats the last point).
  const int lanes = Erosion::lanes(path);
  for (int j = keep; j < octaves; ++j) {
    ErosionGrid::Lattice& l = grid.lattice[j];
    const double h = latticeSpacing(j);
    const std::size_t count = static_cast<std::size_t>(l.columns) * static_cast<std::size_t>(l.rows);
    const std::size_t padded = (count + lanes - 1) / lanes * lanes;
    for (auto* v : {&l.x, &l.z, &l.value, &l.ddx, &l.ddz}) v->resize(padded);
    std::size_t i = 0;
    for (int r = 0; r < l.rows; ++r) {
      for (int c = 0; c < l.columns; ++c, ++i) {
        l.x[i] = static_cast<double>(l.firstX + c) * h;
        l.z[i] = static_cast<double>(l.firstZ + r) * h;
      }
    }
    for (; i < padded; ++i) {
      l.x[i] = l.x[count - 1];
      l.z[i] = l.z[count - 1];
    }
    if (j == 0) l.surroundings.resize(padded);
    filter(j, grid.windows, l.x.data(), l.z.data(), static_cast<int>(padded),
           {l.value.data(), l.ddx.data(), l.ddz.data(), j == 0 ? l.surroundings.data() : nullptr}, path);
  }
}

void Erosion::octaveOnGrid(int j, ErosionGrid& grid, const ErosionSum* sums, int sumCount, bool add, double* surroundings) const {
  const ErosionGrid::Lattice& l = grid.lattice[j];
  const double h = latticeSpacing(j), perH = 1.0 / h;
  const int n = grid.n;
  const continents_kernel::Kernel& kernel = continents_kernel::kernelFor(grid.path);
  const int lanes = kernel.lanes;
  const std::size_t columnCount = static_cast<std::size_t>(n), padded = (columnCount + lanes - 1) / lanes * lanes;
  // Each grid column's blend weights along x, its place t and its lattice column (the padding
  // repeats the last); then row by row: the lattice columns' terms along z, and each point's blend
  // of its two columns, in lanes, to the sums. Where every column is a lattice column in order
  // (the grid's step is the lattice's), a row on a lattice row is those points' own terms: what
  // the blend gives there, without it.
  grid.basis.resize(padded * 9);
  grid.cell.resize(padded);
  erosion_kernel::Blend row{{}, grid.basis.data() + 8 * padded, grid.cell.data(), nullptr, h, perH};
  for (int k = 0; k < 8; ++k) row.weight[k] = grid.basis.data() + k * padded;
  bool latticeColumns = true;
  for (std::size_t c = 0; c < padded; ++c) {
    std::int64_t a;
    double t;
    latticeAxis(grid.x0 + static_cast<int>(std::min(c, columnCount - 1)) * grid.step, perH, a, t);
    const Basis b = hermite(t);
    const double w[9] = {b.a0, b.a1, b.b0, b.b1, b.da0, b.da1, b.db0, b.db1, t};
    for (std::size_t k = 0; k < 9; ++k) grid.basis[k * padded + c] = w[k];
    grid.cell[c] = static_cast<std::int32_t>(a - l.firstX);
    if (c < columnCount && (t != 0.0 || grid.cell[c] != grid.cell[0] + static_cast<std::int32_t>(c))) latticeColumns = false;
  }
  // One column past the lattice's last, for the right column of points on the last (weight 0).
  grid.columnTerms.resize(static_cast<std::size_t>(l.columns + 1) * 4);
  std::fill(grid.columnTerms.end() - 4, grid.columnTerms.end(), 0.0);
  double* columns = grid.columnTerms.data();
  row.columns = columns;
  for (int r = 0; r < n; ++r) {
    std::int64_t b;
    double t;
    latticeAxis(grid.z0 + r * grid.step, perH, b, t);
    const Basis bz = hermite(t);
    const std::size_t row0 = static_cast<std::size_t>(b - l.firstZ) * static_cast<std::size_t>(l.columns);
    const std::size_t row1 = row0 + static_cast<std::size_t>(l.columns);
    const std::size_t first = static_cast<std::size_t>(r) * columnCount;
    const bool onLattice = latticeColumns && t == 0.0;
    if (!onLattice) {
      for (int a = 0; a < l.columns; ++a) store(columnTerms(l, row0 + a, row1 + a, t, bz, h, perH), columns + 4 * a);
    }
    for (int group = 0; group < sumCount; group += erosion_kernel::Rows::kMost) {
      erosion_kernel::Rows to{};
      to.count = std::min(sumCount - group, erosion_kernel::Rows::kMost);
      to.add = add;
      for (int k = 0; k < to.count; ++k) {
        const ErosionSum& sum = sums[group + k];
        to.value[k] = sum.value + first;
        to.ddx[k] = sum.ddx == nullptr ? nullptr : sum.ddx + first;
        to.ddz[k] = sum.ddz == nullptr ? nullptr : sum.ddz + first;
      }
      if (onLattice) {
        const std::size_t at = row0 + static_cast<std::size_t>(grid.cell[0]);
        kernel.onLattice(l.value.data() + at, l.ddx.data() + at, l.ddz.data() + at, n, to);
      } else {
        kernel.blend(row, n, to);
      }
    }
    if (surroundings != nullptr) {
      // The lattice's land, blended as the heights' values (0 for a neighbour past the lattice's
      // end: its weight is 0).
      const double* s = l.surroundings.data();
      const std::size_t rowCount = static_cast<std::size_t>(l.columns) * static_cast<std::size_t>(l.rows);
      const auto at = [&](std::size_t k, int column) { return column < l.columns && k < rowCount ? s[k] : 0.0; };
      for (std::size_t c = 0; c < columnCount; ++c) {
        const int column = grid.cell[c];
        const std::size_t left = row0 + static_cast<std::size_t>(column), right = left + 1;
        surroundings[first + c] = (s[left] * bz.a0 + at(left + l.columns, column) * bz.a1) * row.weight[0][c] +
                                  (at(right, column + 1) * bz.a0 + at(right + l.columns, column + 1) * bz.a1) * row.weight[1][c];
      }
    }
  }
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
  const NoiseSample top = world.sample(x, z, landOctaves(detailOctaves), land);
  const int octaves = octavesFor(detailOctaves);
  // The point as a grid of one; its lattices, their corners' memo and the continents' block are
  // this thread's, kept from one point to the next.
  struct Scratch {
    ErosionGrid grid;
    ContinentsBlock block;
    ErosionCorners memo;
  };
  thread_local std::unique_ptr<Scratch> scratch;
  if (scratch == nullptr) scratch = std::make_unique<Scratch>();
  prepareGrid(world, x, z, 1.0, 1, octaves, scratch->grid, scratch->block, path, &scratch->memo);
  struct Share {
    double value = 0.0, ddx = 0.0, ddz = 0.0;
  } e[kOctaves];
  for (int j = 0; j < octaves; ++j) {
    const ErosionSum share{&e[j].value, &e[j].ddx, &e[j].ddz};
    octaveOnGrid(j, scratch->grid, &share, 1, false, nullptr);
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
    for (int d = 0; d <= Continents::kDetailOctaves; ++d) {
      const int level = std::min(d, detailOctaves);
      partials[d] = eroded(land[landOctaves(level)], level);
    }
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
