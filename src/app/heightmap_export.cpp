#include "app/heightmap_export.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/io/file_write.h"
#include "core/report/stats.h"  // JsonObject
#include "core/terrain/heightmap.h"

namespace sky {

int exportHeightmap(const Settings& s, Host& host) {
  const auto usageError = [](const std::string& problem) {
    std::fprintf(stderr, "skyscape: %s\n", problem.c_str());
    return 2;
  };
  if (!s.exportArea) return usageError("--export-heightmap needs --export-area X,Z,SIZE (metres)");
  const HeightmapArea area{s.exportArea->x, s.exportArea->y, s.exportArea->z, s.exportCell};  // (x, z, size)
  if (const std::string problem = heightmapAreaProblem(area); !problem.empty()) return usageError(problem);

  TerrainParams params;
  params.preset = s.terrain;
  params.erosion = s.erosion;
  params.airfields = s.airfields;
  const Terrain terrain(s.seed, params);
  const int n = heightmapSamples(area);
  std::string error;
  // Opened before the first pass, so a bad path is told at once rather than after it.
  std::unique_ptr<ImageRowWriter> png = host.createGreyPng16(s.exportHeightmapPath, n, n, error);
  const auto writeError = [&] {
    host.fatal(error);
    return 1;
  };
  if (!png) return writeError();
  const int workers = host.workerThreads() + 1;  // the terrain's background threads and this one
  const HeightRange range = heightmapRange(terrain, area, workers);
  const bool written = writeHeightmapRows(terrain, area, range, workers,
                                          [&](const std::vector<std::uint16_t>& row) { return png->writeRow(row, error); });
  if (!written || !png->finish(error)) return writeError();

  JsonObject json;
  json.add("x", area.x).add("z", area.z).add("size", area.size).add("cell", area.cell);
  json.add("min", range.min).add("max", range.max);  // metres that 0 and 65535 stand for
  json.add("seed", static_cast<long long>(s.seed)).add("terrain", terrainPresetName(s.terrain)).add("erosion", s.erosion)
      .add("airfields", s.airfields);
  const std::string jsonPath = heightmapJsonPath(s.exportHeightmapPath);
  if (!writeFile(jsonPath, json.str() + "\n", error)) return writeError();
  std::printf("skyscape: wrote %s (%d x %d samples, %.1f .. %.1f m) and %s\n", s.exportHeightmapPath.c_str(), n, n,
              range.min, range.max, jsonPath.c_str());
  return 0;
}

}  // namespace sky
