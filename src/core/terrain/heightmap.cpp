#include "core/terrain/heightmap.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <thread>

namespace sky {

namespace {

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g m", v);
  return buf;
}

// Bands of whole sampleGrid blocks: each band's rows are sampled as one row of blocks.
constexpr int kBandRows = Terrain::kGridBlock;

struct Band {
  std::vector<double> heights;  // the band's rows, row-major, the area's width
  TileScratch scratch;
};

// Samples the area band by band, up to `workers` bands at once, and hands each band in order
// to `use(firstRow, rows, heights)`; stops (false) when `use` does.
bool forEachBand(const Terrain& terrain, const HeightmapArea& area, int workers,
                 const std::function<bool(int firstRow, int rows, const std::vector<double>& heights)>& use) {
  const int n = heightmapSamples(area);
  const int level = heightmapLevel(terrain.params(), area.cell);
  const int atOnce = SKYSCAPE_HAS_THREADS ? std::max(1, workers) : 1;  // a build without threads: the caller alone
  std::vector<Band> bands(static_cast<std::size_t>(atOnce));
  const auto rowsFrom = [n](int firstRow) { return std::min(kBandRows, n - firstRow); };
  const auto sample = [&](Band& band, int firstRow) {
    terrain.sampleGrid(area.x, area.z + firstRow * area.cell, area.cell, n, rowsFrom(firstRow), level, band.heights,
                       band.scratch);
  };
  for (int round = 0; round < n; round += atOnce * kBandRows) {
    const int count = std::min(atOnce, (n - round + kBandRows - 1) / kBandRows);
    std::vector<std::thread> threads;  // the caller samples the round's first band itself
    for (int i = 1; i < count; ++i) threads.emplace_back(sample, std::ref(bands[static_cast<std::size_t>(i)]), round + i * kBandRows);
    sample(bands[0], round);
    for (std::thread& t : threads) t.join();
    for (int i = 0; i < count; ++i) {
      const int first = round + i * kBandRows;
      if (!use(first, rowsFrom(first), bands[static_cast<std::size_t>(i)].heights)) return false;
    }
  }
  return true;
}

}  // namespace

std::string heightmapAreaProblem(const HeightmapArea& a) {
  if (!(a.cell > 0.0) || !std::isfinite(a.cell)) return "--export-cell must be more than 0 m (it is " + metres(a.cell) + ")";
  if (!(a.size > 0.0) || !std::isfinite(a.size)) return "--export-area's size must be more than 0 m (it is " + metres(a.size) + ")";
  const double cells = a.size / a.cell;
  if (cells + 1.0 > kMaxHeightmapSamples + 0.5) {
    return "--export-area's size of " + metres(a.size) + " in cells of " + metres(a.cell) +
           " (--export-cell) is more than " + std::to_string(kMaxHeightmapSamples) + " samples a side";
  }
  // A whole number of cells, up to rounding in the decimal values typed.
  if (std::fabs(cells - std::round(cells)) > 1e-9 * std::max(1.0, cells) || std::round(cells) < 1.0) {
    return "--export-area's size of " + metres(a.size) + " is not a multiple of --export-cell (" + metres(a.cell) + ")";
  }
  return {};
}

int heightmapSamples(const HeightmapArea& a) { return static_cast<int>(std::lround(a.size / a.cell)) + 1; }

int heightmapLevel(const TerrainParams& params, double cellMetres) {
  if (!std::isfinite(cellMetres)) return 0;
  int level = 0;
  while (params.cellSize * std::ldexp(1.0, level + 1) <= cellMetres) ++level;
  return level;
}

std::uint16_t heightmapValue(double height, const HeightRange& range) {
  if (!(range.max > range.min)) return 0;
  const double v = std::round((height - range.min) / (range.max - range.min) * 65535.0);
  return static_cast<std::uint16_t>(std::clamp(v, 0.0, 65535.0));
}

HeightRange heightmapRange(const Terrain& terrain, const HeightmapArea& area, int workers) {
  double lo = INFINITY, hi = -INFINITY;
  forEachBand(terrain, area, workers, [&](int, int, const std::vector<double>& heights) {
    for (const double h : heights) {
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
    return true;
  });
  return {lo, hi};
}

bool writeHeightmapRows(const Terrain& terrain, const HeightmapArea& area, const HeightRange& range, int workers,
                        const std::function<bool(const std::vector<std::uint16_t>& row)>& writeRow) {
  const std::size_t n = static_cast<std::size_t>(heightmapSamples(area));
  std::vector<std::uint16_t> row(n);
  return forEachBand(terrain, area, workers, [&](int, int rows, const std::vector<double>& heights) {
    for (int r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < n; ++c) row[c] = heightmapValue(heights[static_cast<std::size_t>(r) * n + c], range);
      if (!writeRow(row)) return false;
    }
    return true;
  });
}

std::string heightmapJsonPath(const std::string& imagePath) {
  const std::size_t n = imagePath.size();
  std::string ending = n >= 4 ? imagePath.substr(n - 4) : std::string();
  for (char& c : ending) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return (ending == ".png" ? imagePath.substr(0, n - 4) : imagePath) + ".json";
}

}  // namespace sky
