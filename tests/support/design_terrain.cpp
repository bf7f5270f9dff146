#include "support/design_terrain.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "core/terrain/terrain_colour.h"

namespace sky::design {

namespace {

float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }
float lerp(float t, float a, float b) { return a + t * (b - a); }

// One of 8 gradient directions (axes and diagonals), dotted with the offset (x, z).
float grad(int hash, float x, float z) {
  switch (hash & 7) {
    case 0: return x + z;
    case 1: return -x + z;
    case 2: return x - z;
    case 3: return -x - z;
    case 4: return x;
    case 5: return -x;
    case 6: return z;
    default: return -z;
  }
}

}  // namespace

PerlinNoise::PerlinNoise(std::uint32_t seed) {
  for (int i = 0; i < 256; ++i) p_[static_cast<std::size_t>(i)] = i;
  std::mt19937 random(seed);  // Fisher-Yates with a fixed generator: the same table everywhere
  for (int i = 255; i > 0; --i) std::swap(p_[static_cast<std::size_t>(i)], p_[random() % static_cast<unsigned>(i + 1)]);
  for (int i = 0; i < 256; ++i) p_[static_cast<std::size_t>(i + 256)] = p_[static_cast<std::size_t>(i)];
}

float PerlinNoise::noise(float x, float z) const {
  const float fx = std::floor(x), fz = std::floor(z);
  const int X = static_cast<int>(fx) & 255, Z = static_cast<int>(fz) & 255;
  x -= fx;
  z -= fz;
  const float u = fade(x), v = fade(z);
  const int a = p_[static_cast<std::size_t>(X)] + Z, b = p_[static_cast<std::size_t>(X + 1)] + Z;
  const auto at = [&](int i) { return p_[static_cast<std::size_t>(i)]; };
  return lerp(v, lerp(u, grad(at(a), x, z), grad(at(b), x - 1.0f, z)),
              lerp(u, grad(at(a + 1), x, z - 1.0f), grad(at(b + 1), x - 1.0f, z - 1.0f)));
}

DesignTerrain::DesignTerrain(std::uint32_t seed, const TerrainParams& params) : noise_(seed), params_(params) {}

float DesignTerrain::height(float x, float z) const {
  const FbmParams& f = params_.fbm;
  float sum = static_cast<float>(f.offset);
  float frequency = static_cast<float>(f.frequency), amplitude = static_cast<float>(f.amplitude);
  for (int i = 0; i < f.octaves; ++i) {
    sum += amplitude * noise_.noise(frequency * x, frequency * z);
    frequency *= static_cast<float>(f.lacunarity);
    amplitude *= static_cast<float>(f.persistence);
  }
  return sum;
}

void DesignTerrain::buildChunk(const TileKey& key, TileMesh& out) const {
  const int n = params_.cellsPerTile + 1;
  const float step = static_cast<float>(params_.cellSize * std::ldexp(1.0, key.level));
  out.key = key;
  out.origin = tileOrigin(params_, key);
  out.vertices.resize(static_cast<std::size_t>(n) * n);
  const float ox = static_cast<float>(out.origin.x), oz = static_cast<float>(out.origin.z);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const float x = ox + static_cast<float>(c) * step, z = oz + static_cast<float>(r) * step;
      const float y = height(x, z);
      const float hl = height(x - 1.0f, z), hr = height(x + 1.0f, z);
      const float hd = height(x, z - 1.0f), hu = height(x, z + 1.0f);
      const glm::vec3 v1(2.0f, hr - hl, 0.0f), v2(0.0f, hu - hd, 2.0f);
      const glm::vec3 nrm = glm::normalize(glm::cross(v2, v1));
      const glm::vec3 col = terrainColour(y, 1.0f - nrm.y);
      const auto byte = [](float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
      out.vertices[static_cast<std::size_t>(r) * n + c] = {static_cast<float>(c) * step, y, static_cast<float>(r) * step,
                                                           nrm.x, nrm.y, nrm.z, byte(col.r), byte(col.g), byte(col.b), 255, y};
    }
  }
}

}  // namespace sky::design
