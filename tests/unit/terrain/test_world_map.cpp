// The map's picture (core/terrain/world_map.h): its square and pixels map to the world and back,
// it is drawn in a fixed number of steps and shown only whole, its pixels are the height
// function's sea and land where the map's centre samples it, and the colours read as a map does:
// deeper sea darker, slopes lit from the north-west.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>

#include "core/terrain/heightmap.h"
#include "core/terrain/terrain.h"
#include "core/terrain/terrain_colour.h"
#include "core/terrain/world_map.h"
#include "core/math/fnv.h"

namespace sky {
namespace {

constexpr int kSteps = kMapBlocks * kMapBlocks + kMapBlocks;  // the blocks of heights, then the bands coloured

TerrainParams worldParams() {
  TerrainParams p;
  p.preset = TerrainPreset::Continents;
  p.erosion = p.airfields = true;
  return p;
}

// Draws the whole picture of `view`; the steps it took.
int draw(WorldMap& map, const Terrain& terrain, const MapView& view) {
  map.begin(view);
  int steps = 0;
  while (map.drawing()) {
    map.step(terrain);
    ++steps;
  }
  return steps;
}

TEST(WorldMap, PicturePixelsMapToTheWorldAndBack) {
  const MapView v{glm::dvec2(1200.0, -800.0), 80000.0};
  EXPECT_DOUBLE_EQ(v.toPicture(v.centre).x, kMapPixels / 2.0);
  EXPECT_DOUBLE_EQ(v.toPicture(v.centre).y, kMapPixels / 2.0);
  const glm::dvec2 corner = v.toWorld(glm::dvec2(0.0));
  EXPECT_DOUBLE_EQ(corner.x, 1200.0 - 40000.0);
  EXPECT_DOUBLE_EQ(corner.y, -800.0 - 40000.0);
  const glm::dvec2 east = v.toPicture(v.centre + glm::dvec2(10000.0, 0.0)), south = v.toPicture(v.centre + glm::dvec2(0.0, 10000.0));
  EXPECT_GT(east.x, kMapPixels / 2.0);  // east to the right, south down
  EXPECT_GT(south.y, kMapPixels / 2.0);
  const glm::dvec2 p(17.25, 203.5);
  EXPECT_LT(glm::length(v.toPicture(v.toWorld(p)) - p), 1e-9);
}

TEST(WorldMap, IsShownOnlyWholeAfterItsStepsAndTheSameEachTime) {
  const Terrain terrain(1, worldParams());
  WorldMap map;
  EXPECT_FALSE(map.hasPicture());
  EXPECT_FALSE(map.step(terrain)) << "a step with nothing begun did something";
  const MapView first{glm::dvec2(0.0), 80000.0};
  map.begin(first);
  for (int i = 1; i < kSteps; ++i) {
    EXPECT_FALSE(map.step(terrain));
    EXPECT_FALSE(map.hasPicture()) << "shown after " << i << " steps";
  }
  EXPECT_TRUE(map.step(terrain));
  EXPECT_TRUE(map.hasPicture());
  EXPECT_FALSE(map.drawing());
  EXPECT_EQ(map.shown(), first);
  EXPECT_EQ(map.revision(), 1);
  const std::uint64_t hash = fnv(kFnvStart, map.rgba().data(), map.rgba().size());

  // The next picture leaves this one shown until it is whole; begun again midway, it starts over.
  const MapView second{glm::dvec2(20000.0, 0.0), 40000.0};
  map.begin(second);
  for (int i = 0; i < 5; ++i) map.step(terrain);
  EXPECT_EQ(map.shown(), first);
  EXPECT_EQ(fnv(kFnvStart, map.rgba().data(), map.rgba().size()), hash);
  EXPECT_EQ(draw(map, terrain, second), kSteps);
  EXPECT_EQ(map.shown(), second);
  EXPECT_NE(fnv(kFnvStart, map.rgba().data(), map.rgba().size()), hash);
  EXPECT_EQ(draw(map, terrain, first), kSteps);
  EXPECT_EQ(fnv(kFnvStart, map.rgba().data(), map.rgba().size()), hash) << "the same square drawn again differs";
  EXPECT_EQ(map.revision(), 3);

  map.clear();  // a new world
  EXPECT_FALSE(map.hasPicture());
  EXPECT_FALSE(map.drawing());
}

TEST(WorldMap, PixelsAreTheHeightFunctionsSeaAndLand) {
  const Terrain terrain(1, worldParams());
  WorldMap map;
  const MapView view{glm::dvec2(-4000.0, 2000.0), 80000.0};
  draw(map, terrain, view);
  const int level = heightmapLevel(terrain.params(), view.pixelMetres());
  int sea = 0, land = 0;
  for (int z = 3; z < kMapPixels; z += 16) {
    for (int x = 5; x < kMapPixels; x += 16) {
      const glm::dvec2 w = view.toWorld(glm::dvec2(x + 0.5, z + 0.5));
      const NoiseSample s = terrain.sampleAtLevel(w.x, w.y, level);
      const std::uint8_t* p = &map.rgba()[(static_cast<std::size_t>(z) * kMapPixels + x) * 4];
      EXPECT_EQ(p[3], 255);
      if (s.value < -5.0) {  // the sea: blue
        ++sea;
        EXPECT_GT(p[2], p[0] + 30) << "not the sea's blue at " << w.x << ", " << w.y;
      } else if (s.value > 5.0 && s.value < 1800.0) {  // the land's own colours under the snow: never the sea's blue
        ++land;
        EXPECT_LE(p[2], p[1]) << "land as blue as the sea at " << w.x << ", " << w.y << " (" << s.value << " m)";
      }
    }
  }
  EXPECT_GT(sea, 10);  // the coast near the origin has both
  EXPECT_GT(land, 10);
}

TEST(WorldMap, DeeperSeaIsDarkerAndSlopesAreLitFromTheNorthWest) {
  const MapPixel shallow = mapPixel(TerrainPreset::Continents, -2.0, 0.0, 0.0, 0.0);
  const MapPixel deep = mapPixel(TerrainPreset::Continents, -200.0, 0.0, 0.0, 0.0);
  EXPECT_LT(deep.r + deep.g + deep.b, shallow.r + shallow.g + shallow.b);
  // Flat land is the land's own colour.
  const glm::vec3 grass = continentsColour(300.0f, 0.0f, 0.6f);
  const MapPixel flat = mapPixel(TerrainPreset::Continents, 300.0, 0.0, 0.0, 0.6);
  EXPECT_NEAR(flat.r, grass.r * 255.0f, 0.5f);
  EXPECT_NEAR(flat.g, grass.g * 255.0f, 0.5f);
  EXPECT_NEAR(flat.b, grass.b * 255.0f, 0.5f);
  // Rising to the south-east (facing north-west, the light) and rising to the north-west.
  const MapPixel lit = mapPixel(TerrainPreset::Continents, 300.0, 0.05, 0.05, 0.6);
  const MapPixel shaded = mapPixel(TerrainPreset::Continents, 300.0, -0.05, -0.05, 0.6);
  EXPECT_GT(lit.g, flat.g);
  EXPECT_LT(shaded.g, flat.g);
  // The original design's world has its own table (its water below 0 m included).
  const glm::vec3 snow = terrainColour(60.0f, 0.0f);
  const MapPixel classic = mapPixel(TerrainPreset::Classic, 60.0, 0.0, 0.0, 0.5);
  EXPECT_NEAR(classic.b, snow.b * 255.0f, 0.5f);
}

}  // namespace
}  // namespace sky
