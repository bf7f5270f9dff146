#include "core/terrain/world_map.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/terrain/heightmap.h"  // heightmapLevel: the level whose grid matches a pixel
#include "core/terrain/terrain_colour.h"

namespace sky {

namespace {

constexpr double kRelief = 3.0;       // the relief's exaggeration in the shading: hills read at 300 m a pixel
constexpr double kDeepest = 80.0;     // metres of sea below which its blue is the deep water's
const glm::dvec3 kLight = glm::normalize(glm::dvec3(-1.0, 1.5, -1.0));  // from the north-west, as maps are lit

std::uint8_t byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

}  // namespace

MapPixel mapPixel(TerrainPreset preset, double height, double ddx, double ddz, double moisture) {
  if (height < 0.0) {
    const double deep = std::clamp(-height / kDeepest, 0.0, 1.0);
    const glm::dvec3 c = glm::mix(glm::dvec3(colours::kShallowWater), glm::dvec3(colours::kDeepWater), deep);
    return {byte(c.r), byte(c.g), byte(c.b)};
  }
  const double steepness = 1.0 - 1.0 / std::sqrt(1.0 + ddx * ddx + ddz * ddz);
  const float h = static_cast<float>(height), s = static_cast<float>(steepness);
  const glm::dvec3 land = preset == TerrainPreset::Classic ? glm::dvec3(terrainColour(h, s))
                                                           : glm::dvec3(continentsColour(h, s, static_cast<float>(moisture)));
  const glm::dvec3 normal = glm::normalize(glm::dvec3(-kRelief * ddx, 1.0, -kRelief * ddz));
  // 1 on the flat, brighter facing the light, darker away from it.
  const double shade = std::clamp(glm::dot(normal, kLight) / kLight.y, 0.45, 1.35);
  const glm::dvec3 c = land * shade;
  return {byte(c.r), byte(c.g), byte(c.b)};
}

WorldMap::WorldMap()
    : heights_(static_cast<std::size_t>(kMapPixels) * kMapPixels),
      rgba_(static_cast<std::size_t>(kMapPixels) * kMapPixels * 4, 0),
      colouring_(rgba_.size(), 0) {}

void WorldMap::clear() {
  hasPicture_ = false;
  next_ = -1;
}

void WorldMap::begin(const MapView& view) {
  drawing_ = view;
  next_ = 0;
}

bool WorldMap::step(const Terrain& terrain) {
  if (next_ < 0) return false;
  constexpr int n = Terrain::kGridBlock, kSampled = kMapBlocks * kMapBlocks;
  if (next_ < kSampled) {
    const int bx = next_ % kMapBlocks, bz = next_ / kMapBlocks;
    const double cell = drawing_.pixelMetres();
    // Each sample at its pixel's middle.
    const glm::dvec2 first = drawing_.toWorld(glm::dvec2(bx * n + 0.5, bz * n + 0.5));
    terrain.sampleGrid(first.x, first.y, cell, n, n, heightmapLevel(terrain.params(), cell), block_, scratch_);
    for (int r = 0; r < n; ++r) {
      std::copy_n(block_.begin() + static_cast<std::ptrdiff_t>(r) * n, n,
                  heights_.begin() + static_cast<std::ptrdiff_t>(bz * n + r) * kMapPixels + bx * n);
    }
  } else {
    colourRows(terrain, (next_ - kSampled) * n, n);
  }
  if (++next_ < kSampled + kMapBlocks) return false;
  next_ = -1;
  shown_ = drawing_;
  rgba_.swap(colouring_);
  ++revision_;
  hasPicture_ = true;
  return true;
}

void WorldMap::colourRows(const Terrain& terrain, int firstRow, int rows) {
  const double cell = drawing_.pixelMetres();
  const auto at = [&](int x, int z) {
    x = std::clamp(x, 0, kMapPixels - 1);
    z = std::clamp(z, 0, kMapPixels - 1);
    return heights_[static_cast<std::size_t>(z) * kMapPixels + x];
  };
  for (int z = firstRow; z < firstRow + rows; ++z) {
    for (int x = 0; x < kMapPixels; ++x) {
      // Central differences (one-sided at the picture's edges count the same cell twice: a little flatter).
      const double ddx = (at(x + 1, z) - at(x - 1, z)) / (2.0 * cell), ddz = (at(x, z + 1) - at(x, z - 1)) / (2.0 * cell);
      const glm::dvec2 world = drawing_.toWorld(glm::dvec2(x + 0.5, z + 0.5));
      const double h = at(x, z);
      const MapPixel p = mapPixel(terrain.params().preset, h, ddx, ddz, h < 0.0 ? 0.0 : terrain.moistureAt(world.x, world.y));
      std::uint8_t* out = &colouring_[(static_cast<std::size_t>(z) * kMapPixels + x) * 4];
      out[0] = p.r;
      out[1] = p.g;
      out[2] = p.b;
      out[3] = 255;
    }
  }
}

}  // namespace sky
