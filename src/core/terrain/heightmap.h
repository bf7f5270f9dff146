// The heights of a square of the world as a 16-bit greyscale image (skyscape --export-heightmap,
// docs/automation.md): one sample per cell corner, column 0 at the square's x and row 0 at its z
// (+x to the right, +z down the image), heights mapped linearly from [min, max] metres onto
// 0..65535. The samples are those of the level of detail whose grid matches the cell
// (heightmapLevel): the octaves that grid can show, as the view draws it. The image is sampled
// in bands of rows, so even the largest (16384^2 samples) never needs to be whole in memory.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/terrain/terrain.h"

namespace sky {

struct HeightmapArea {
  double x = 0.0, z = 0.0;  // metres: the corner with the smallest x and z
  double size = 0.0;        // metres along each side
  double cell = 0.0;        // metres between samples
};

inline constexpr int kMaxHeightmapSamples = 16384;  // along a side

// What is wrong with the area, naming its flags (--export-area, --export-cell); "" when it can
// be exported: a cell over 0 m, a size that is a positive multiple of it, at most
// kMaxHeightmapSamples samples a side.
std::string heightmapAreaProblem(const HeightmapArea& area);
// Samples along a side, one per cell corner: size / cell + 1 (for an area without a problem).
int heightmapSamples(const HeightmapArea& area);
// The level whose grid the cell matches: the largest L with cellSize * 2^L <= cell (level 0 for
// cells under twice the finest grid's).
int heightmapLevel(const TerrainParams& params, double cellMetres);

struct HeightRange {
  double min = 0.0, max = 0.0;  // metres
};
// A height as a 16-bit sample: min is 0, max 65535, linearly between, rounded to the nearest;
// 0 everywhere when max == min.
std::uint16_t heightmapValue(double height, const HeightRange& range);

// The two passes over the area, each in bands of rows sampled `workers` at once (a thread each;
// 1 or less, or a build without threads: all on the caller). The first finds the sampled heights' extremes; the second
// hands each row, top first, as values of `range` to `writeRow`, and stops (false) at the first
// row it refuses. Both sample the same points the same way, so the extremes are 0 and 65535.
HeightRange heightmapRange(const Terrain& terrain, const HeightmapArea& area, int workers);
bool writeHeightmapRows(const Terrain& terrain, const HeightmapArea& area, const HeightRange& range, int workers,
                        const std::function<bool(const std::vector<std::uint16_t>& row)>& writeRow);

// The description's file beside the image: its path with .json for .png, else with .json added.
std::string heightmapJsonPath(const std::string& imagePath);

}  // namespace sky
