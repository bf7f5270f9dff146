// skyscape-bench: terrain generation speed, and the far view's selection. Prints figures;
// asserts nothing about time.
//   (a) the original design's algorithm (tests/support/design_terrain.h): classic Perlin in
//       float over a seeded permutation table, FBM per point, 4 extra height queries per
//       vertex for central-difference normals, height-band colour. The headline ratio.
//   (r) the same per-point structure over the project's own noise in double
//       (tests/support/reference_terrain.h): the generator (b) must agree with it.
//   (b) the project's generator, classic preset: per-row/column lattice axes, hashes per lattice
//       cell, analytic gradients.
//   (c) the continents preset (--terrain continents, core/terrain/continents.h): 19-23 octaves with
//       second derivatives per vertex on turned lattices, over tiles spread across 1000 km
//       (sea, plains and ranges: the ranges evaluate their ridges too, so they cost more), and
//       the tiles of coarser levels over the same places, which leave out the finest octaves.
// All single-threaded in one run; their ratios are what matters on a noisy machine.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/math/camera.h"
#include "core/math/frustum.h"
#include "core/terrain/lod_selection.h"
#include "core/terrain/tile_builder.h"
#include "core/terrain/tile_texels.h"
#include "support/design_terrain.h"
#include "support/reference_terrain.h"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The far view's selection (--lod on) without GL: for a fixed camera 300 m up looking east
// with every node ready, the patches by level and their triangles (a patch of c x c cells:
// 2c^2), the tiles streamed (every direction, so turning shows no holes) and the GPU memory
// they take (pages of 512 layers of (c + 1)^2 texels of 16 bytes: render/terrain_renderer.h),
// whose count bounds the draw calls, and the selection's CPU time, for view distances from 2
// to 100 km, with the growth per doubling. The frames themselves: tests/bench/lod_frames.mjs.
void benchLevelOfDetail(const sky::TerrainParams& params) {
  using namespace sky;
  const LodParams lod;
  Camera camera;
  camera.position = {0.0, 300.0, 0.0};
  camera.lookAlong({1.0, -0.05, 0.0}, {0.0, 1.0, 0.0});
  camera.aspect = 16.0f / 9.0f;
  const std::size_t cells = static_cast<std::size_t>(params.cellsPerTile);
  const double trianglesPerPatch = 2.0 * cells * cells;
  const double layersPerPage = 512.0;
  const double bytesPerPage = static_cast<double>((cells + 1) * (cells + 1) * sizeof(TileTexel)) * layersPerPage;
  std::printf("== level of detail (--lod on), selection only, camera 300 m up, all nodes ready\n");
  std::printf("%8s %8s %10s %8s %6s %10s %9s  %s\n", "view km", "patches", "triangles", "streamed", "pages",
              "memory MB", "select ms", "patches by level");
  double lastPatches = 0.0, lastKm = 0.0;
  for (const double km : {2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    camera.farPlane = static_cast<float>(km * 1000.0 * 1.1);
    const Frustum frustum(camera.projectionMatrix() * camera.rotationViewMatrix());
    LodQuery q;
    q.eye = camera.position;
    q.eyeHeight = 300.0;
    q.viewMetres = km * 1000.0;
    q.frustum = &frustum;
    q.ready = [](const TileKey&, float& lo, float& hi) {
      lo = -200.0f;
      hi = 2000.0f;
      return true;
    };
    LodSelection selection;
    double best = 1e30;
    for (int round = 0; round < 5; ++round) {
      const auto t = Clock::now();
      selection = selectLod(params, lod, q);
      best = std::min(best, secondsSince(t));
    }
    int perLevel[16] = {};
    for (const DrawPatch& p : selection.draw) ++perLevel[std::min(p.key.level, 15)];
    std::string levels;
    for (int l = 0; l <= lodTopLevel(lod, q.viewMetres) && l < 16; ++l) levels += std::to_string(perLevel[l]) + " ";
    const double patches = static_cast<double>(selection.draw.size());
    LodQuery everyWay = q;
    everyWay.frustum = nullptr;
    const double streamed = static_cast<double>(selectLod(params, lod, everyWay).wanted.size());
    const double pages = std::ceil(streamed / layersPerPage);
    std::printf("%8.0f %8.0f %10.0f %8.0f %6.0f %10.1f %9.3f  %s", km, patches, patches * trianglesPerPatch, streamed,
                pages, pages * bytesPerPage / (1024.0 * 1024.0), best * 1000.0, levels.c_str());
    if (lastPatches > 0.0) std::printf(" (x%.2f per doubling)", std::pow(patches / lastPatches, 1.0 / std::log2(km / lastKm)));
    std::printf("\n");
    lastPatches = patches;
    lastKm = km;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sky;
  const int tiles = argc > 1 ? std::max(1, std::atoi(argv[1])) : 24;
  const Terrain terrain(42);
  const int n = terrain.params().cellsPerTile + 1;
  const double verticesPerTile = static_cast<double>(n) * n;
  std::vector<TileKey> keys;
  for (int i = 0; i < tiles; ++i) keys.push_back({0, i * 7 - 40, i * 3 - 20});

  // Agreement first: a benchmark of a wrong generator is worthless.
  double worstHeight = 0.0, worstNormal = 0.0;
  TileScratch scratch;
  for (int i = 0; i < std::min(tiles, 4); ++i) {
    TileMesh a, b;
    reference::buildTile(terrain, keys[static_cast<std::size_t>(i)], a);
    terrain.buildTile(keys[static_cast<std::size_t>(i)], b, scratch);
    for (std::size_t v = 0; v < a.vertices.size(); ++v) {
      const TerrainVertex &va = a.vertices[v], &vb = b.vertices[v];
      worstHeight = std::max(worstHeight, static_cast<double>(std::fabs(va.py - vb.py)));
      worstNormal = std::max({worstNormal, static_cast<double>(std::fabs(va.nx - vb.nx)),
                              static_cast<double>(std::fabs(va.ny - vb.ny)), static_cast<double>(std::fabs(va.nz - vb.nz))});
    }
  }
  std::printf("agreement of (b) with (r): max |height| = %.2e m (limit 1e-3), max |normal| = %.2e (limit 1e-2)\n",
              worstHeight, worstNormal);
  if (worstHeight > 1e-3 || worstNormal > 1e-2) {
    std::printf("FAIL: the generators disagree\n");
    return 1;
  }

  // Interleave rounds so drift in machine speed hits all alike; keep the best of each.
  const design::DesignTerrain original(42, terrain.params());
  double bestA = 1e30, bestR = 1e30, bestB = 1e30;
  TileMesh mesh;
  for (int round = 0; round < 3; ++round) {
    auto t = Clock::now();
    for (const TileKey& k : keys) original.buildChunk(k, mesh);
    bestA = std::min(bestA, secondsSince(t));
    t = Clock::now();
    for (const TileKey& k : keys) reference::buildTile(terrain, k, mesh);
    bestR = std::min(bestR, secondsSince(t));
    t = Clock::now();
    for (const TileKey& k : keys) terrain.buildTile(k, mesh, scratch);
    bestB = std::min(bestB, secondsSince(t));
  }
  const auto ns = [&](double seconds) { return seconds * 1e9 / (tiles * verticesPerTile); };
  std::printf("(a) original design : %8.1f ns/vertex (float Perlin + table, 4 normal queries, colour)\n", ns(bestA));
  std::printf("(r) per-point double: %8.1f ns/vertex (our noise, the design's structure)\n", ns(bestR));
  std::printf("(b) skyscape        : %8.1f ns/vertex (height + analytic normal + colour)\n", ns(bestB));
  std::printf("speed-up a/b        : %8.1fx (against the design's algorithm)\n", bestA / bestB);
  std::printf("speed-up r/b        : %8.1fx\n", bestR / bestB);

  TerrainParams continentsParams;
  continentsParams.preset = TerrainPreset::Continents;
  const Terrain continents(42, continentsParams);
  std::vector<TileKey> spread;
  for (int i = 0; i < tiles; ++i) spread.push_back({0, (i * 977) % 7800 - 3900, (i * 613) % 7800 - 3900});
  double bestC = 1e30, slowestTile = 0.0;
  for (int round = 0; round < 3; ++round) {
    double total = 0.0, slowest = 0.0;
    for (const TileKey& k : spread) {
      const auto t = Clock::now();
      continents.buildTile(k, mesh, scratch);
      const double s = secondsSince(t);
      total += s;
      slowest = std::max(slowest, s);
    }
    if (total < bestC) {
      bestC = total;
      slowestTile = slowest;
    }
  }
  std::printf("(c) continents      : %8.1f ns/vertex (--terrain continents; slowest tile %.1f ns/vertex, in a range)\n",
              ns(bestC), slowestTile * 1e9 / verticesPerTile);
  std::printf("cost c/b            : %8.1fx (continents against classic)\n", bestC / bestB);
  // Coarse levels evaluate fewer detail octaves (Continents::detailOctavesAt): the tiles of
  // levels 3 and 6 that hold the same places.
  for (const int level : {3, 6}) {
    std::vector<TileKey> coarse;
    for (const TileKey& k : spread) {
      const glm::dvec3 o = tileOrigin(continents.params(), k);
      coarse.push_back(tileAt(continents.params(), o.x, o.z, level));
    }
    double best = 1e30;
    for (int round = 0; round < 3; ++round) {
      const auto t = Clock::now();
      for (const TileKey& k : coarse) continents.buildTile(k, mesh, scratch);
      best = std::min(best, secondsSince(t));
    }
    std::printf("(c) level %d         : %8.1f ns/vertex (%d of %d detail octaves; %.2fx level 0's cost)\n", level, ns(best),
                Continents::detailOctavesAt(level), Continents::kDetailOctaves, best / bestC);
  }

  // Throughput with every worker thread (where this runtime has threads).
  const int workers = SKYSCAPE_HAS_THREADS ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : 0;
  if (workers > 0) {
    auto shared = std::make_shared<const Terrain>(42);
    TileBuilder builder(shared, workers);
    const int count = tiles * 8;
    const auto t = Clock::now();
    for (int i = 0; i < count; ++i) builder.submit({0, i, -i});
    int done = 0;
    while (done < count) {
      done += static_cast<int>(builder.collect().size());
      std::this_thread::yield();
    }
    const double s = secondsSince(t);
    std::printf("throughput          : %8.0f tiles/s with %d worker threads (%d x %d vertices)\n", count / s, workers, n, n);
  } else {
    std::printf("throughput          : %8.0f tiles/s on the main thread (no threads in this runtime)\n", tiles / bestB);
  }
  benchLevelOfDetail(terrain.params());
  return 0;
}
