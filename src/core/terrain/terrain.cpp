#include "core/terrain/terrain.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/terrain/forest.h"
#include "core/terrain/terrain_colour.h"

namespace sky {

double tileSize(const TerrainParams& p, int level) {
  return p.cellSize * p.cellsPerTile * std::ldexp(1.0, level);
}

TileKey tileAt(const TerrainParams& p, double x, double z, int level) {
  const double size = tileSize(p, level);
  return {level, static_cast<std::int64_t>(std::floor(x / size)),
          static_cast<std::int64_t>(std::floor(z / size))};
}

glm::dvec3 tileOrigin(const TerrainParams& p, const TileKey& key) {
  const double size = tileSize(p, key.level);
  return {static_cast<double>(key.x) * size, 0.0, static_cast<double>(key.z) * size};
}

std::vector<std::uint16_t> buildTileIndices(int cells) {
  std::vector<std::uint16_t> indices;
  indices.reserve(static_cast<std::size_t>(cells) * cells * 6);
  const int stride = cells + 1;
  for (int r = 0; r < cells; ++r) {
    for (int c = 0; c < cells; ++c) {
      const auto i00 = static_cast<std::uint16_t>(r * stride + c);
      const auto i10 = static_cast<std::uint16_t>(i00 + 1);
      const auto i01 = static_cast<std::uint16_t>(i00 + stride);
      const auto i11 = static_cast<std::uint16_t>(i01 + 1);
      // Counter-clockwise seen from +y (x east, z south).
      indices.insert(indices.end(), {i00, i01, i10, i10, i01, i11});
    }
  }
  return indices;
}

float coarseHeightAt(const std::vector<float>& heights, int cells, int c, int r) {
  const int n = cells + 1;
  const auto h = [&](int cc, int rr) { return heights[static_cast<std::size_t>(rr) * n + cc]; };
  const bool oddC = c % 2 != 0, oddR = r % 2 != 0;
  if (oddC && oddR) return 0.5f * (h(c + 1, r - 1) + h(c - 1, r + 1));
  if (oddC) return 0.5f * (h(c - 1, r) + h(c + 1, r));
  if (oddR) return 0.5f * (h(c, r - 1) + h(c, r + 1));
  return h(c, r);
}

glm::dvec3 defaultStart(const Terrain& terrain, double headingRadians) {
  if (terrain.params().preset != TerrainPreset::Continents) return glm::dvec3(0.0);
  const glm::dvec2 facing(std::cos(headingRadians), std::sin(headingRadians));
  return landNear(terrain, 0.0, 0.0, 30.0, 600.0, 500.0, 100000.0, facing) * glm::dvec3(1, 0, 1);
}

glm::dvec3 landNear(const Terrain& terrain, double x, double z, double lowest, double highest, double step,
                    double radius, glm::dvec2 facing) {
  const auto land = [&](double px, double pz, glm::dvec3& out) {
    const double h = terrain.heightAt(px, pz);
    if (!(h >= lowest && h <= highest)) return false;
    for (const double ahead : {1000.0, 2000.0, 4000.0, 6000.0, 8000.0}) {
      if (terrain.heightAt(px + ahead * facing.x, pz + ahead * facing.y) <= 0.0) return false;
    }
    out = {px, h, pz};
    return true;
  };
  glm::dvec3 found;
  if (land(x, z, found)) return found;
  const int rings = static_cast<int>(radius / step);
  for (int ring = 1; ring <= rings; ++ring) {
    // The ring's square, side by side, each side from one corner up to the next.
    for (int i = -ring; i < ring; ++i) {
      const double a = i * step, r = ring * step;
      if (land(x + a, z - r, found) || land(x + r, z + a, found) || land(x - a, z + r, found) ||
          land(x - r, z - a, found)) {
        return found;
      }
    }
  }
  return {x, terrain.heightAt(x, z), z};
}

Terrain::Terrain(std::uint32_t seed, const TerrainParams& params)
    : params_(params), fbm_(seed, params.fbm), continents_(seed), erosion_(seed), airfields_(seed) {
  if (params_.preset == TerrainPreset::Classic) params_.airfields = false;
}

namespace {

glm::vec3 normalFromGradient(double ddx, double ddz) {
  return glm::normalize(glm::vec3(static_cast<float>(-ddx), 1.0f, static_cast<float>(-ddz)));
}

std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

// The continents' colour of vertex i from the colours' octaves (sampleContinentsTile), and the
// erosion's crease where the world is eroded.
glm::vec3 continentsTint(const TileScratch& s, std::size_t i, bool eroded) {
  const glm::vec3 n = normalFromGradient(s.tintDdx[i], s.tintDdz[i]);
  return continentsLandColour(static_cast<float>(s.tintValue[i]), 1.0f - n.y, s.moisture[i], eroded ? s.crease[i] : 0.0f,
                              eroded ? s.sediment[i] : 0.0f);
}

}  // namespace

glm::vec3 Terrain::normalAt(double x, double z) const {
  const NoiseSample s = sample(x, z);
  return normalFromGradient(s.ddx, s.ddz);
}

NoiseSample Terrain::landAtLevel(double x, double z, int level) const {
  if (params_.preset == TerrainPreset::Classic) return fbm_.sample(x, z);
  const int octaves = Continents::detailOctavesAt(level);
  return params_.erosion ? erosion_.sample(continents_, x, z, octaves, nullptr, nullptr, Continents::kColourOctaves, path_)
                         : continents_.sample(x, z, octaves);
}

NoiseSample Terrain::sampleAtLevel(double x, double z, int level) const {
  NoiseSample s = landAtLevel(x, z, level);
  if (!params_.airfields) return s;
  thread_local std::vector<Airfield> fields;
  airfieldsNear(x, z, x, z, fields);
  for (const Airfield& f : fields) s = levelGround(f, x, z, s);
  return s;
}

double Terrain::moistureAt(double x, double z) const {
  if (params_.preset == TerrainPreset::Classic) return 0.5;
  if (params_.airfields) {
    thread_local std::vector<Airfield> fields;
    airfieldsNear(x, z, x, z, fields);
    for (const Airfield& f : fields) {
      if (inClearing(f, x, z)) return 0.0;
    }
  }
  return continents_.moistureAt(x, z);
}

namespace {

// The level whose heights the airfields are placed on: coarse enough to be cheap (the flat hides
// the finer octaves under it).
constexpr int kAirfieldLandLevel = 3;

}  // namespace

void Terrain::airfieldsNear(double minX, double minZ, double maxX, double maxZ, std::vector<Airfield>& out) const {
  out.clear();
  if (!params_.airfields) return;
  airfields_.near([this](double x, double z) { return landAtLevel(x, z, kAirfieldLandLevel).value; }, minX, minZ, maxX, maxZ,
                  out);
}

void Terrain::levelAirfields(const glm::dvec3& origin, double step, int n, TileScratch& s) const {
  const std::size_t count = static_cast<std::size_t>(n) * n;
  s.clearing.assign(count, 0);
  if (!params_.airfields) return;
  const double far = (n - 1) * step;
  airfieldsNear(origin.x, origin.z, origin.x + far, origin.z + far, s.airfields);
  for (const Airfield& f : s.airfields) {
    for (int r = 0; r < n; ++r) {
      // World coordinates exactly as heightAt() is asked for them: origin + index * step.
      const double z = origin.z + r * step;
      if (std::abs(z - f.centre.y) > airfield::kReach) continue;  // beyond the field's ground and clearing
      for (int c = 0; c < n; ++c) {
        const double x = origin.x + c * step;
        if (std::abs(x - f.centre.x) > airfield::kReach) continue;
        const std::size_t i = static_cast<std::size_t>(r) * n + c;
        if (inClearing(f, x, z)) s.clearing[i] = 1;
        const FlatWeight w = flatWeight(f, x, z);
        if (w.weight == 0.0) continue;
        const auto level = [&](std::vector<double>& value, std::vector<double>& ddx, std::vector<double>& ddz) {
          const NoiseSample l = levelGround(w, f.elevation, {value[i], ddx[i], ddz[i]});
          value[i] = l.value, ddx[i] = l.ddx, ddz[i] = l.ddz;
        };
        level(s.value, s.ddx, s.ddz);
        level(s.coarseValue, s.coarseDdx, s.coarseDdz);
        level(s.tintValue, s.tintDdx, s.tintDdz);
        if (params_.erosion) {
          const float keep = static_cast<float>(1.0 - w.weight);
          s.crease[i] *= keep;
          s.sediment[i] *= keep;
        }
      }
    }
  }
}

namespace {

std::size_t roundUp(std::size_t v, std::size_t multiple) { return (v + multiple - 1) / multiple * multiple; }

}  // namespace

void Terrain::sampleClassicTile(const glm::dvec3& origin, double step, const classic_kernel::Kernel& kernel,
                                TileScratch& s) const {
  using classic_kernel::kColumnBlock;
  using classic_kernel::kColumnTerms;
  const int n = params_.cellsPerTile + 1;
  const int octaves = fbm_.params().octaves;
  const double offset = fbm_.params().offset;
  // Rows padded to whole lanes (the padding columns are evaluated and left unused), the tile to
  // whole vertex lanes.
  const int stride = static_cast<int>(roundUp(static_cast<std::size_t>(n), kColumnBlock));
  const int count = static_cast<int>(roundUp(static_cast<std::size_t>(n), static_cast<std::size_t>(kernel.columnLanes)));
  const std::size_t total = roundUp(static_cast<std::size_t>(stride) * n, classic_kernel::kVertexBlock);
  const std::size_t line = static_cast<std::size_t>(stride);
  const std::size_t corners = 2 * line + 1;  // corner gradients a row of cells can need
  s.value.resize(total);
  s.ddx.resize(total);
  s.ddz.resize(total);
  // Per octave: the axes of the columns and of the rows (AxisArrays), each column's corner index,
  // the corner gradients of the row of cells the rows are in, and the column terms for it.
  s.axes.resize(static_cast<std::size_t>(octaves) * 8 * line);
  s.corners.resize(static_cast<std::size_t>(octaves) * line);
  s.cornerGradients.resize(static_cast<std::size_t>(octaves) * classic_kernel::kCornerGradient * corners);
  s.columnTerms.resize(static_cast<std::size_t>(octaves) * kColumnTerms * line);
  struct OctaveLattice {
    classic_kernel::AxisArrays columns, rows;
    std::int32_t* corner;
    double* gradients;  // classic_kernel::kCornerGradient doubles per corner index
    double* terms;
    std::int64_t firstCell, hashedRowCell;
    std::size_t span;  // cells the columns span, plus one: their corners
    bool perColumn;
  };
  OctaveLattice lattice[Fbm::kMaxOctaves];
  const double* terms[Fbm::kMaxOctaves];
  classic_kernel::RowTerms rows[Fbm::kMaxOctaves];

  for (int i = 0; i < octaves; ++i) {
    OctaveLattice& o = lattice[i];
    const std::size_t k = static_cast<std::size_t>(i);
    double* a = &s.axes[k * 8 * line];
    o.columns = {a, a + line, a + 2 * line, a + 3 * line};
    o.rows = {a + 4 * line, a + 5 * line, a + 6 * line, a + 7 * line};
    o.corner = &s.corners[k * line];
    o.gradients = &s.cornerGradients[k * classic_kernel::kCornerGradient * corners];
    o.terms = &s.columnTerms[k * kColumnTerms * line];
    terms[i] = o.terms;
    // World coordinates exactly as heightAt() forms them: origin + index * step.
    const double f = fbm_.octaveFrequency(i);
    kernel.latticeAxes(origin.x, step, f, stride, o.columns);
    kernel.latticeAxes(origin.z, step, f, stride, o.rows);
    // The corner hashes of a row of cells: of every cell the columns span where they share cells,
    // of each column's own corners where they are sparser (coarse levels: many cells a vertex).
    o.firstCell = static_cast<std::int64_t>(o.columns.cell[0]);
    o.span = static_cast<std::size_t>(static_cast<std::int64_t>(o.columns.cell[stride - 1]) - o.firstCell) + 2;
    o.perColumn = o.span > 2 * line;
    for (int c = 0; c < stride; ++c) {
      o.corner[c] = o.perColumn ? 2 * c : static_cast<std::int32_t>(static_cast<std::int64_t>(o.columns.cell[c]) - o.firstCell);
    }
    o.hashedRowCell = static_cast<std::int64_t>(o.rows.cell[0]) - 1;
    const double amplitude = fbm_.octaveAmplitude(i);
    rows[i].amplitude = amplitude;
    rows[i].amplitudeFrequency = amplitude * f;
  }

  for (int r = 0; r < n; ++r) {
    for (int i = 0; i < octaves; ++i) {
      OctaveLattice& o = lattice[i];
      const std::int64_t rowCell = static_cast<std::int64_t>(o.rows.cell[r]);
      if (rowCell != o.hashedRowCell) {
        // Corner hashes change only when the row enters a new cell, and with them the terms of
        // gradientNoise (noise.h) that depend on the column alone.
        const std::uint32_t seed = fbm_.octaveSeed(i);
        const auto put = [&](std::size_t k, std::int64_t cell) {
          const std::uint32_t g0 = latticeHash(seed, cell, rowCell) & 7u, g1 = latticeHash(seed, cell, rowCell + 1) & 7u;
          double* to = o.gradients + classic_kernel::kCornerGradient * k;
          to[0] = kGradX[g0];
          to[1] = kGradZ[g0];
          to[2] = kGradX[g1];
          to[3] = kGradZ[g1];
        };
        if (o.perColumn) {
          for (int c = 0; c < stride; ++c) {
            const std::int64_t cell = static_cast<std::int64_t>(o.columns.cell[c]);
            put(2 * static_cast<std::size_t>(c), cell);
            put(2 * static_cast<std::size_t>(c) + 1, cell + 1);
          }
        } else {
          for (std::size_t k = 0; k < o.span; ++k) put(k, o.firstCell + static_cast<std::int64_t>(k));
        }
        o.hashedRowCell = rowCell;
        kernel.columnTerms(o.gradients, o.corner, o.columns.t, o.columns.w, o.columns.dw, stride, o.terms);
      }
      const double t = o.rows.t[r];
      rows[i].tz0 = t;
      rows[i].tz1 = t - 1.0;
      rows[i].wz = o.rows.w[r];
      rows[i].dwz = o.rows.dw[r];
    }
    const std::size_t at = static_cast<std::size_t>(r) * line;
    double *value = &s.value[at], *ddx = &s.ddx[at], *ddz = &s.ddz[at];
    kernel.sumOctaves(terms, rows, octaves, offset, count, value, ddx, ddz);
    // The padding the kernel's lanes do not reach: what an empty sum is.
    for (int c = count; c < stride; ++c) {
      value[c] = offset;
      ddx[c] = ddz[c] = 0.0;
    }
  }
  for (std::size_t i = static_cast<std::size_t>(n) * line; i < total; ++i) {
    s.value[i] = offset;
    s.ddx[i] = s.ddz[i] = 0.0;
  }
}

void Terrain::buildClassicTile(const TileKey& key, TileMesh& out, TileScratch& s, SimdPath path) const {
  const classic_kernel::Kernel& kernel = classic_kernel::kernelFor(path);
  const int cells = params_.cellsPerTile;
  const int n = cells + 1;
  const std::size_t count = static_cast<std::size_t>(n) * n;
  const double step = params_.cellSize * std::ldexp(1.0, key.level);
  const glm::dvec3 origin = tileOrigin(params_, key);
  sampleClassicTile(origin, step, kernel, s);
  const std::size_t total = s.value.size();
  const std::size_t stride = roundUp(static_cast<std::size_t>(n), classic_kernel::kColumnBlock);
  for (std::vector<float>* v : {&s.height, &s.nx, &s.ny, &s.nz}) v->resize(total);
  s.rgba.resize(total);
  static const classic_kernel::ClassicColourTable colours = classicColourTable();
  kernel.finish(s.value.data(), s.ddx.data(), s.ddz.data(), static_cast<int>(total), colours,
                {s.height.data(), s.nx.data(), s.ny.data(), s.nz.data(), s.rgba.data()});

  out.key = key;
  out.origin = origin;
  out.vertices.resize(count);
  float minH = INFINITY, maxH = -INFINITY;
  const float* height = s.height.data();
  for (int r = 0; r < n; ++r) {
    const float* row = height + static_cast<std::size_t>(r) * stride;
    for (int c = 0; c < n; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * n + c, j = static_cast<std::size_t>(r) * stride + c;
      const float h = row[c];
      const std::uint32_t rgba = s.rgba[j];
      // classic has all its octaves at every level: the next level's normal and heights are its
      // own, the coarse height coarseHeightAt's of this tile's heights, here on the padded rows.
      const bool oddC = c % 2 != 0, oddR = r % 2 != 0;
      const float coarse = oddC && oddR ? 0.5f * (row[c + 1 - stride] + row[c - 1 + stride])
                           : oddC       ? 0.5f * (row[c - 1] + row[c + 1])
                           : oddR       ? 0.5f * (row[c - stride] + row[c + stride])
                                        : h;
      out.vertices[i] = {static_cast<float>(c * step), h, static_cast<float>(r * step), s.nx[j], s.ny[j], s.nz[j],
                         static_cast<std::uint8_t>(rgba), static_cast<std::uint8_t>(rgba >> 8),
                         static_cast<std::uint8_t>(rgba >> 16), static_cast<std::uint8_t>(rgba >> 24), coarse,
                         s.nx[j], s.nz[j]};
      minH = std::min(minH, h);
      maxH = std::max(maxH, h);
    }
  }
  out.minHeight = minH;
  out.maxHeight = maxH;
}

void Terrain::sampleContinentsTile(const glm::dvec3& origin, double step, int n, int level, SimdPath path,
                                   TileScratch& s) const {
  const std::size_t count = static_cast<std::size_t>(n) * n;
  // The eroded world's land keeps fewer (Erosion::landOctaves): its gullies are the detail below.
  const auto land = [&](int octaves) { return params_.erosion ? Erosion::landOctaves(octaves) : octaves; };
  const int octaves = land(Continents::detailOctavesAt(level));
  const int coarser = land(Continents::detailOctavesAt(level + 1));
  const int tint = land(std::min(Continents::detailOctavesAt(level), Continents::kColourOctaves));
  const int kept[2] = {coarser, tint};
  for (std::vector<double>* v :
       {&s.value, &s.ddx, &s.ddz, &s.coarseValue, &s.coarseDdx, &s.coarseDdz, &s.tintValue, &s.tintDdx, &s.tintDdz}) {
    v->resize(count);
  }
  s.moisture.resize(count);
  s.continentsBlock.resize(1);
  ContinentsBlock& b = s.continentsBlock.front();
  for (std::size_t first = 0; first < count; first += ContinentsBlock::kPoints) {
    b.count = static_cast<int>(std::min<std::size_t>(ContinentsBlock::kPoints, count - first));
    for (int k = 0; k < b.count; ++k) {
      // World coordinates exactly as heightAt() is asked for them: origin + index * step.
      const std::size_t i = first + static_cast<std::size_t>(k);
      const int r = static_cast<int>(i / static_cast<std::size_t>(n)), c = static_cast<int>(i % static_cast<std::size_t>(n));
      b.x[k] = origin.x + c * step;
      b.z[k] = origin.z + r * step;
    }
    continents_.sampleBlock(b, octaves, kept, path);
    for (int k = 0; k < b.count; ++k) {
      const std::size_t i = first + static_cast<std::size_t>(k);
      s.value[i] = b.value[k];
      s.ddx[i] = b.ddx[k];
      s.ddz[i] = b.ddz[k];
      s.coarseValue[i] = b.keptValue[0][k];
      s.coarseDdx[i] = b.keptDdx[0][k];
      s.coarseDdz[i] = b.keptDdz[0][k];
      s.tintValue[i] = b.keptValue[1][k];
      s.tintDdx[i] = b.keptDdx[1][k];
      s.tintDdz[i] = b.keptDdz[1][k];
      s.moisture[i] = static_cast<float>(b.moisture[k]);
    }
  }
}

void Terrain::erodeContinentsTile(const glm::dvec3& origin, double step, int n, int level, SimdPath path, TileScratch& s) const {
  const int detail = Continents::detailOctavesAt(level);
  const int octaves = Erosion::octavesFor(detail);
  const int coarser = Erosion::octavesFor(Continents::detailOctavesAt(level + 1));
  const int tint = Erosion::octavesFor(std::min(detail, Continents::kColourOctaves));
  // The points sampleContinentsTile sampled: origin + index * step.
  erosion_.prepareGrid(continents_, origin.x, origin.z, step, n, octaves, s.erosionGrid, s.continentsBlock.front(), path,
                       &s.erosionCorners);
  const std::size_t count = static_cast<std::size_t>(n) * n;
  s.erosionSurroundings.resize(count);
  s.crease.resize(count);
  std::vector<double>& crease = s.erosionCrease;
  crease.assign(count, 0.0);
  if (octaves == 0) std::copy(s.tintValue.begin(), s.tintValue.begin() + static_cast<std::ptrdiff_t>(count), s.erosionSurroundings.begin());
  // Where the next level's land is the level's (the same land octaves: level 0's), its heights
  // are the level's after its first `coarser` erosion octaves, the same additions in the same
  // order: copied then rather than summed again.
  const bool coarseIsPartial = Erosion::landOctaves(detail) == Erosion::landOctaves(Continents::detailOctavesAt(level + 1));
  const auto copyCoarse = [&] {
    const auto n = static_cast<std::ptrdiff_t>(count);
    std::copy(s.value.begin(), s.value.begin() + n, s.coarseValue.begin());
    std::copy(s.ddx.begin(), s.ddx.begin() + n, s.coarseDdx.begin());
    std::copy(s.ddz.begin(), s.ddz.begin() + n, s.coarseDdz.begin());
  };
  // Each height gets its own level's octaves, in order (Erosion::sample).
  for (int j = 0; j < octaves; ++j) {
    if (coarseIsPartial && j == coarser) copyCoarse();
    // Added to the level's heights, the next level's (j < coarser) and the colours' (j < tint).
    ErosionSum sums[4] = {{s.value.data(), s.ddx.data(), s.ddz.data()}};
    int sumCount = 1;
    if (j < coarser && !coarseIsPartial) sums[sumCount++] = {s.coarseValue.data(), s.coarseDdx.data(), s.coarseDdz.data()};
    if (j < tint) {
      sums[sumCount++] = {s.tintValue.data(), s.tintDdx.data(), s.tintDdz.data()};
      sums[sumCount++] = {crease.data(), nullptr, nullptr};
    }
    erosion_.octaveOnGrid(j, s.erosionGrid, sums, sumCount, true, j == 0 ? s.erosionSurroundings.data() : nullptr);
  }
  if (coarseIsPartial && coarser >= octaves) copyCoarse();
  s.sediment.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    s.crease[i] = static_cast<float>(Erosion::colourCrease(crease[i], tint));
    s.sediment[i] = static_cast<float>(Erosion::colourSediment(
        s.tintValue[i], std::sqrt(s.tintDdx[i] * s.tintDdx[i] + s.tintDdz[i] * s.tintDdz[i]), s.erosionSurroundings[i]));
  }
}

void Terrain::sampleGrid(double x0, double z0, double step, int columns, int rows, int level, std::vector<double>& heights,
                         TileScratch& s) const {
  heights.resize(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows));
  if (params_.preset == TerrainPreset::Classic) {
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < columns; ++c) heights[static_cast<std::size_t>(r) * columns + c] = fbm_.height(x0 + c * step, z0 + r * step);
    }
    return;
  }
  // Square blocks of kBlock points, each sampled as a tile is (the same points: x0 + index * step).
  constexpr int kBlock = kGridBlock;
  for (int br = 0; br < rows; br += kBlock) {
    for (int bc = 0; bc < columns; bc += kBlock) {
      const glm::dvec3 origin(x0 + bc * step, 0.0, z0 + br * step);
      sampleContinentsTile(origin, step, kBlock, level, path_, s);
      if (params_.erosion) erodeContinentsTile(origin, step, kBlock, level, path_, s);
      levelAirfields(origin, step, kBlock, s);
      for (int r = br; r < std::min(rows, br + kBlock); ++r) {
        for (int c = bc; c < std::min(columns, bc + kBlock); ++c) {
          heights[static_cast<std::size_t>(r) * columns + c] = s.value[static_cast<std::size_t>(r - br) * kBlock + (c - bc)];
        }
      }
    }
  }
}

void Terrain::plantForest(const TileKey& key, TileMesh& out, TileScratch& s) const {
  out.key = key;
  out.vertices.clear();
  out.trees.clear();
  const TileKey finest{0, key.x, key.z};
  out.origin = tileOrigin(params_, finest);
  const int half = params_.cellsPerTile / 2;
  if (params_.cellsPerTile % 2 != 0) return;
  // The cells' centres: vertex (2i + 1, 2j + 1) of the finest tile, origin + index * step as a
  // tile forms its vertices (integers in metres: the same doubles).
  const double step = 2.0 * params_.cellSize;
  const glm::dvec3 first = out.origin + glm::dvec3(params_.cellSize, 0.0, params_.cellSize);
  const std::size_t count = static_cast<std::size_t>(half) * half;
  if (params_.preset == TerrainPreset::Classic) {
    s.value.resize(count), s.ddx.resize(count), s.ddz.resize(count), s.moisture.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      const NoiseSample n = fbm_.sample(first.x + static_cast<double>(i % half) * step, first.z + static_cast<double>(i / half) * step);
      s.value[i] = n.value, s.ddx[i] = n.ddx, s.ddz[i] = n.ddz, s.moisture[i] = 0.5f;
    }
  } else {
    sampleContinentsTile(first, step, half, 0, path_, s);
    if (params_.erosion) erodeContinentsTile(first, step, half, 0, path_, s);
    levelAirfields(first, step, half, s);
  }
  const float cell = static_cast<float>(step);
  float lo = INFINITY, hi = -INFINITY;
  for (int j = 0; j < half; ++j) {
    for (int i = 0; i < half; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * half + i;
      ForestGround g;
      g.height = static_cast<float>(s.value[k]);
      g.normal = normalFromGradient(s.ddx[k], s.ddz[k]);
      g.moisture = params_.preset == TerrainPreset::Classic || s.clearing[k] == 0 ? static_cast<float>(toByte(s.moisture[k])) / 255.0f : 0.0f;
      g.coarseHeight = g.height;
      g.coarseNormal = g.normal;
      Tree t;
      if (!treeOfCell(seed(), params_.preset, cell, finest.x * half + i, finest.z * half + j, g, t)) continue;
      t.x += static_cast<float>((2 * i + 1) * params_.cellSize);
      t.z += static_cast<float>((2 * j + 1) * params_.cellSize);
      lo = std::min(lo, t.base);
      hi = std::max(hi, t.base + t.height);
      out.trees.push_back(t);
    }
  }
  out.minHeight = out.trees.empty() ? 0.0f : lo;
  out.maxHeight = out.trees.empty() ? 0.0f : hi;
}

void Terrain::buildTile(const TileKey& key, TileMesh& out, TileScratch& s, SimdPath path) const {
  if (params_.preset == TerrainPreset::Classic) {
    buildClassicTile(key, out, s, path);
    return;
  }
  const int cells = params_.cellsPerTile;
  const int n = cells + 1;
  const std::size_t count = static_cast<std::size_t>(n) * n;
  const double step = params_.cellSize * std::ldexp(1.0, key.level);
  const glm::dvec3 origin = tileOrigin(params_, key);
  sampleContinentsTile(origin, step, n, key.level, path, s);
  if (params_.erosion) erodeContinentsTile(origin, step, n, key.level, path, s);
  levelAirfields(origin, step, n, s);
  s.coarseHeights.resize(count);
  for (std::size_t i = 0; i < count; ++i) s.coarseHeights[i] = static_cast<float>(s.coarseValue[i]);

  out.key = key;
  out.origin = origin;
  out.vertices.resize(count);
  float minH = INFINITY, maxH = -INFINITY;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * n + c;
      const float h = static_cast<float>(s.value[i]);
      const glm::vec3 nrm = normalFromGradient(s.ddx[i], s.ddz[i]);
      // The land under the beach, which terrain.frag draws per fragment; alpha: the moisture
      // (none in an airfield's clearing: no forest there).
      const glm::vec3 col = continentsTint(s, i, params_.erosion);
      // The next level's normal, from one octave fewer.
      const glm::vec3 coarseNrm = normalFromGradient(s.coarseDdx[i], s.coarseDdz[i]);
      out.vertices[i] = {static_cast<float>(c * step), h, static_cast<float>(r * step),
                         nrm.x, nrm.y, nrm.z, toByte(col.r), toByte(col.g), toByte(col.b),
                         s.clearing[i] ? std::uint8_t{0} : toByte(s.moisture[i]), h,
                         coarseNrm.x, coarseNrm.z};
      minH = std::min(minH, h);
      maxH = std::max(maxH, h);
    }
  }
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) out.vertices[static_cast<std::size_t>(r) * n + c].coarseHeight = coarseHeightAt(s.coarseHeights, cells, c, r);
  }
  out.minHeight = minH;
  out.maxHeight = maxH;
}

}  // namespace sky
