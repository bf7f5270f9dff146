// The heightmap export's sampling (--export-heightmap, core/terrain/heightmap.h): which areas can
// be exported, the level whose grid the cell matches, heights to 16-bit values, and the rows the
// two passes give (the level's heights, the same for any number of workers). The PNG itself is
// the desktop's (libpng) and is checked end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/terrain/heightmap.h"

namespace sky {
namespace {

TerrainParams params(TerrainPreset preset, bool erosion) {
  TerrainParams p;
  p.preset = preset;
  p.erosion = erosion;
  return p;
}

std::vector<std::vector<std::uint16_t>> rowsOf(const Terrain& t, const HeightmapArea& area, const HeightRange& range,
                                               int workers) {
  std::vector<std::vector<std::uint16_t>> rows;
  EXPECT_TRUE(writeHeightmapRows(t, area, range, workers, [&](const std::vector<std::uint16_t>& row) {
    rows.push_back(row);
    return true;
  }));
  return rows;
}

TEST(Heightmap, AnAreaIsAWholeNumberOfCellsAndAtMost16384SamplesASide) {
  EXPECT_EQ(heightmapAreaProblem({1000, 2000, 512, 8}), "");
  EXPECT_EQ(heightmapSamples({1000, 2000, 512, 8}), 65);
  EXPECT_EQ(heightmapAreaProblem({0, 0, 100, 0.1}), "") << "decimal cells: a multiple up to rounding";
  EXPECT_EQ(heightmapSamples({0, 0, 100, 0.1}), 1001);
  EXPECT_EQ(heightmapAreaProblem({-5e9, 5e9, 16383, 1}), "") << "16384 samples a side";
  EXPECT_EQ(heightmapSamples({-5e9, 5e9, 16383, 1}), 16384);

  const std::string notMultiple = heightmapAreaProblem({0, 0, 500, 8});
  EXPECT_NE(notMultiple.find("--export-area"), std::string::npos) << notMultiple;
  EXPECT_NE(notMultiple.find("multiple of --export-cell"), std::string::npos) << notMultiple;
  EXPECT_NE(heightmapAreaProblem({0, 0, 4, 8}).find("multiple"), std::string::npos) << "less than one cell";
  EXPECT_NE(heightmapAreaProblem({0, 0, 0, 8}).find("--export-area"), std::string::npos);
  EXPECT_NE(heightmapAreaProblem({0, 0, -512, 8}).find("--export-area"), std::string::npos);
  EXPECT_NE(heightmapAreaProblem({0, 0, 512, 0}).find("--export-cell"), std::string::npos);
  EXPECT_NE(heightmapAreaProblem({0, 0, 512, -8}).find("--export-cell"), std::string::npos);
  const std::string tooMany = heightmapAreaProblem({0, 0, 16384, 1});  // 16385 samples
  EXPECT_NE(tooMany.find("--export-area"), std::string::npos) << tooMany;
  EXPECT_NE(tooMany.find("more than 16384 samples a side"), std::string::npos) << tooMany;
  EXPECT_NE(heightmapAreaProblem({0, 0, 1e10, 1e-300}).find("more than 16384"), std::string::npos) << "no overflow";
}

TEST(Heightmap, TheLevelIsTheOneWhoseGridTheCellMatches) {
  const TerrainParams p;  // 4 m cells at level 0
  EXPECT_EQ(heightmapLevel(p, 0.5), 0);
  EXPECT_EQ(heightmapLevel(p, 4), 0);
  EXPECT_EQ(heightmapLevel(p, 7.9), 0);
  EXPECT_EQ(heightmapLevel(p, 8), 1);
  EXPECT_EQ(heightmapLevel(p, 15.9), 1);
  EXPECT_EQ(heightmapLevel(p, 16), 2);
  EXPECT_EQ(heightmapLevel(p, 100), 4);  // 64 m
  EXPECT_EQ(heightmapLevel(p, 4096), 10);
}

TEST(Heightmap, HeightsMapLinearlyOntoSixteenBits) {
  const HeightRange r{-120.0, 2500.0};
  EXPECT_EQ(heightmapValue(-120.0, r), 0);
  EXPECT_EQ(heightmapValue(2500.0, r), 65535);
  EXPECT_EQ(heightmapValue(-120.0 + 2620.0 * 0.5, r), 32768);  // 32767.5 rounds up
  EXPECT_EQ(heightmapValue(-120.0 + 2620.0 / 65535.0 * 1000.4, r), 1000);
  EXPECT_EQ(heightmapValue(-500.0, r), 0) << "clamped";
  EXPECT_EQ(heightmapValue(9000.0, r), 65535) << "clamped";
  EXPECT_EQ(heightmapValue(42.0, HeightRange{42.0, 42.0}), 0) << "a flat area is all 0";
}

TEST(Heightmap, TheDescriptionSitsBesideTheImage) {
  EXPECT_EQ(heightmapJsonPath("out/map.png"), "out/map.json");
  EXPECT_EQ(heightmapJsonPath("MAP.PNG"), "MAP.json");
  EXPECT_EQ(heightmapJsonPath("map"), "map.json");
  EXPECT_EQ(heightmapJsonPath("map.png.old"), "map.png.old.json");
}

TEST(Heightmap, RowsAreTheLevelsHeightsTopRowAtTheAreasZ) {
  // 141 samples a side: three bands of rows, the last one short; 8 m cells are level 1's grid.
  const HeightmapArea area{1000, 2000, 1120, 8};
  for (const TerrainParams& p : {params(TerrainPreset::Continents, true), params(TerrainPreset::Classic, false)}) {
    const Terrain t(3, p);
    const int n = heightmapSamples(area);
    ASSERT_EQ(n, 141);
    double lo = 1e300, hi = -1e300;
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        const double h = t.sampleAtLevel(area.x + c * area.cell, area.z + r * area.cell, 1).value;
        lo = std::min(lo, h);
        hi = std::max(hi, h);
      }
    }
    const HeightRange range = heightmapRange(t, area, 2);
    EXPECT_EQ(range.min, lo);
    EXPECT_EQ(range.max, hi);
    ASSERT_LT(range.min, range.max);

    const auto rows = rowsOf(t, area, range, 2);
    ASSERT_EQ(rows.size(), 141u);
    std::uint16_t least = 65535, most = 0;
    for (int r = 0; r < n; ++r) {
      ASSERT_EQ(rows[static_cast<std::size_t>(r)].size(), 141u);
      for (int c = 0; c < n; ++c) {
        const std::uint16_t v = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
        least = std::min(least, v);
        most = std::max(most, v);
        if ((r * n + c) % 37 == 0) {
          const double h = t.sampleAtLevel(area.x + c * area.cell, area.z + r * area.cell, 1).value;
          EXPECT_EQ(v, heightmapValue(h, range)) << "column " << c << ", row " << r;
        }
      }
    }
    EXPECT_EQ(least, 0) << "the lowest sample is 0";
    EXPECT_EQ(most, 65535) << "the highest is 65535";
    EXPECT_EQ(rowsOf(t, area, range, 1), rows) << "one worker gives the same rows";
    EXPECT_EQ(rowsOf(t, area, range, 5), rows) << "and so do five";
  }
}

TEST(Heightmap, AWriterThatRefusesARowStopsTheExport) {
  const Terrain t(1, params(TerrainPreset::Continents, false));
  const HeightmapArea area{0, 0, 64 * 100, 64};
  int calls = 0;
  EXPECT_FALSE(writeHeightmapRows(t, area, heightmapRange(t, area, 1), 1, [&](const std::vector<std::uint16_t>&) {
    return ++calls < 3;
  }));
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace sky
