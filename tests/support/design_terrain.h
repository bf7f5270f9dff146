// The original design's terrain generator as its report describes it: the benchmark's
// yardstick. Classic Perlin noise in float over a permutation table shuffled by the seed, the
// quintic fade, FBM summed per point (6 octaves, persistence 0.5, lacunarity 2.0, one noise
// for every octave), each vertex's normal from four more height queries one metre either side
// (V1 = (2, hR - hL, 0), V2 = (0, hU - hD, 2), N = normalize(V2 x V1)), and the height-band
// colour. It is not the project's world (that hashes its lattice, in double): it is the
// design's algorithm, at the project's tile size, for an honest comparison of speed.
#pragma once

#include <array>
#include <cstdint>

#include "core/math/noise.h"
#include "core/terrain/terrain.h"

namespace sky::design {

class PerlinNoise {
 public:
  explicit PerlinNoise(std::uint32_t seed);  // 0..255 shuffled by the seed, then repeated
  float noise(float x, float z) const;       // about -1..1, 0 at the lattice points
  const std::array<int, 512>& table() const { return p_; }

 private:
  std::array<int, 512> p_{};
};

class DesignTerrain {
 public:
  DesignTerrain(std::uint32_t seed, const TerrainParams& params = {});
  float height(float x, float z) const;  // metres: offset + sum of the octaves
  // One chunk of params' tile size the design's way: (x, y, z, normal, colour) per vertex.
  void buildChunk(const TileKey& key, TileMesh& out) const;

 private:
  PerlinNoise noise_;
  TerrainParams params_;
};

}  // namespace sky::design
