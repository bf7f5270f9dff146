// skyscape-bench: terrain generation speed, and the far view's selection. Prints figures;
// asserts nothing about time.
//   (a) the original design's algorithm (tests/support/design_terrain.h): classic Perlin in
//       float over a seeded permutation table, FBM per point, 4 extra height queries per
//       vertex for central-difference normals, height-band colour. The headline ratio.
//   (r) the same per-point structure over the project's own noise in double
//       (tests/support/reference_terrain.h): the generator (b) must agree with it.
//   (b) the project's generator, classic preset: per-row/column lattice axes, hashes per lattice
//       cell, analytic gradients, in each SIMD path this build and CPU have (classic_kernel.h:
//       scalar, SSE2, AVX2 natively; scalar, SIMD128 in WebAssembly), at levels 0, 3 and 6.
//   (c) the continents preset (--terrain continents, core/terrain/continents.h): 19-23 octaves with
//       second derivatives per vertex on turned lattices, over tiles spread across 1000 km
//       (sea, plains and ranges: the ranges evaluate their ridges too, so they cost more), and
//       the tiles of levels 3 and 6 over the same places, which leave out the finest octaves; in
//       each SIMD path (its detail octaves in lanes: continents_kernel.h).
// All single-threaded in one run; their ratios are what matters on a noisy machine. Then the
// forests' placement a tile against the tile's cost, the
// tile builder's throughput with 1, 2, ... worker threads (where the runtime has threads), and
// the sound's synthesis a second of sound (core/audio/flight_sound.h).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/audio/flight_sound.h"
#include "core/math/camera.h"
#include "core/math/frustum.h"
#include "core/terrain/forest.h"
#include "core/terrain/runway_lights.h"
#include "core/terrain/lod_selection.h"
#include "core/terrain/tile_builder.h"
#include "core/terrain/tile_texels.h"
#include "core/terrain/world_map.h"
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

// The forests' placement (--trees, forest.h's plantTrees, which the tile builder runs after each
// finest tile): its cost a tile against the tile's own, over 6 x 6 tiles of a dense forest in the
// default world (seed 1, eroded continents, 7 km west of the start), best of 7 interleaved rounds;
// the builder's throughput with trees is the tile's cost over the tile's and the placement's.
void benchForests() {
  using namespace sky;
  TerrainParams params;
  params.preset = TerrainPreset::Continents;
  params.erosion = true;
  params.trees = true;
  const Terrain terrain(1, params);
  const TileKey corner = tileAt(params, -7100.0, 2100.0);
  constexpr int kSide = 6;
  std::vector<TileMesh> meshes(kSide * kSide);
  TileScratch scratch;
  double build = 1e30, plant = 1e30;
  std::size_t trees = 0;
  for (int round = 0; round < 7; ++round) {
    auto t = Clock::now();
    for (int i = 0; i < kSide * kSide; ++i) terrain.buildTile({0, corner.x + i % kSide, corner.z + i / kSide}, meshes[i], scratch);
    build = std::min(build, secondsSince(t));
    t = Clock::now();
    for (TileMesh& m : meshes) plantTrees(terrain.seed(), params, m);
    plant = std::min(plant, secondsSince(t));
    trees = 0;
    for (const TileMesh& m : meshes) trees += m.trees.size();
  }
  const double tiles = kSide * kSide;
  std::printf("== forests (--trees), eroded continents, a dense forest, one thread: %d x %d level-0 tiles\n", kSide, kSide);
  std::printf("trees a tile        : %8.1f (of %d cells; %zu bytes a tree)\n", trees / tiles,
              (params.cellsPerTile / 2) * (params.cellsPerTile / 2), sizeof(Tree));
  std::printf("tile, trees off     : %8.1f us\n", build / tiles * 1e6);
  std::printf("placement a tile    : %8.1f us (x%.3f the tile's cost)\n", plant / tiles * 1e6, plant / build);
  std::printf("throughput with trees: %.3f of without (budget: at least 0.8)\n", build / (build + plant));
}

// The airfields (--airfields, on by default in the continents): deciding the 100 cells of 20 km
// around the origin from a new world (what a 100 km view asks for at the start, on the builder's
// threads), and the finest tiles over and around the airfield nearest the origin (its runway,
// the blend and the land past it, 16 x 32 tiles of 128 m), built with airfields on and off, best
// of 5 interleaved rounds once the cells are decided; the lights the nearest has; the GPU's share
// is the terrain shader's loop over at most TerrainRenderer::kRunways runways a land fragment and
// one draw call of points at night.
void benchAirfields() {
  using namespace sky;
  TerrainParams params;
  params.preset = TerrainPreset::Continents;
  params.erosion = true;
  params.airfields = true;
  const Terrain on(1, params);
  auto t = Clock::now();
  std::vector<Airfield> fields;
  on.airfieldsNear(-100000.0, -100000.0, 100000.0, 100000.0, fields);
  const double place = secondsSince(t);
  const std::size_t placed = fields.size();
  on.airfieldsNear(-20000.0, -20000.0, 20000.0, 20000.0, fields);
  const Airfield* nearest = nullptr;
  for (const Airfield& f : fields) {
    if (!nearest || glm::length(f.centre) < glm::length(nearest->centre)) nearest = &f;
  }
  if (!nearest) return;
  params.airfields = false;
  const Terrain off(1, params);
  // The tiles across the field: 2 km wide, 4 km along z (the nearest's runway runs north-south).
  const TileKey corner = tileAt(params, nearest->centre.x - 1024.0, nearest->centre.y - 2048.0);
  constexpr int kAcross = 16, kAlong = 32;
  TileMesh mesh;
  TileScratch scratch;
  double withFields = 1e30, without = 1e30;
  for (int round = 0; round < 5; ++round) {
    for (const Terrain* terrain : {&on, &off}) {
      t = Clock::now();
      for (int i = 0; i < kAcross * kAlong; ++i) terrain->buildTile({0, corner.x + i % kAcross, corner.z + i / kAcross}, mesh, scratch);
      (terrain == &on ? withFields : without) = std::min(terrain == &on ? withFields : without, secondsSince(t));
    }
  }
  std::vector<RunwayLight> lights;
  runwayLights(*nearest, on, lights);
  const double tiles = kAcross * kAlong;
  std::printf("== airfields (--airfields), eroded continents, one thread\n");
  std::printf("placement           : %8.1f ms for the 100 cells around the origin (%zu airfields)\n", place * 1000.0, placed);
  std::printf("tile, airfields off : %8.1f us (over and around %s, %.0f x %.0f m)\n", without / tiles * 1e6,
              (airfieldName(1, *nearest) + " " + nearest->runwayName()).c_str(), nearest->length, nearest->width);
  std::printf("tile, airfields on  : %8.1f us (x%.3f; budget: at most x1.10 over an airfield)\n", withFields / tiles * 1e6,
              withFields / without);
  // Only the tiles within an airfield's reach level anything; the rest look up a cell or two.
  const double reached = static_cast<double>(placed) * std::pow(2.0 * airfield::kReach + 128.0, 2.0) / 4e10;
  std::printf("tiles in reach      : %8.2f %% of the 200 km square (all of the world's extra cost: x%.4f)\n", 100.0 * reached,
              1.0 + reached * (withFields / without - 1.0));
  std::printf("lights              : %8zu at %s (one draw call of points for all within 30 km)\n", lights.size(),
              airfieldName(1, *nearest).c_str());
}

// The map (N, core/terrain/world_map.h): a picture of the default 80 km square drawn a block a
// frame: the worst step's time (what a frame pays while the map draws: a block of heights, or a
// band of rows coloured) and the picture's whole, against a frame at 60 fps; closed, it costs nothing.
void benchMap() {
  using namespace sky;
  TerrainParams params;
  params.preset = TerrainPreset::Continents;
  params.erosion = params.airfields = true;
  const Terrain terrain(1, params);
  WorldMap map;
  double worstBlock = 0.0, worstBand = 0.0, whole = 1e30;
  int steps = 0;
  for (int round = 0; round < 3; ++round) {  // the first places the airfields too
    map.begin(MapView{glm::dvec2(-4000.0 * round, 0.0), 80000.0});
    double sum = 0.0;
    steps = 0;
    for (bool done = false; !done; ++steps) {
      const auto t = Clock::now();
      done = map.step(terrain);
      const double s = secondsSince(t);
      sum += s;
      double& worst = steps < kMapBlocks * kMapBlocks ? worstBlock : worstBand;
      if (round > 0) worst = std::max(worst, s);
    }
    whole = std::min(whole, sum);
  }
  std::printf("== map (N): an 80 km square, %d x %d pixels in %d steps (one a frame), eroded continents\n", kMapPixels, kMapPixels,
              steps);
  std::printf("a block of heights  : %8.2f ms at worst (%.0f %% of a 60 fps frame)\n", worstBlock * 1e3, worstBlock * 6000.0);
  std::printf("a band coloured     : %8.2f ms at worst (%.0f %% of a 60 fps frame)\n", worstBand * 1e3, worstBand * 6000.0);
  std::printf("the whole picture   : %8.1f ms over %d frames; closed: nothing\n", whole * 1e3, steps);
}

// The sound's synthesis (--volume, on by default; the speakers or --audio-out): the main thread's
// time to make a second of sound, best of 5, as a share of one core, with everything sounding
// (engine, wind, whistle, horn) and with the engine alone; off, nothing is made.
void benchSound() {
  using namespace sky;
  std::vector<float> buffer(2 * sound::kSampleRate);
  std::printf("== sound: the flight's synthesis, one thread, 48 kHz stereo (goal: under 1 %% of a core)\n");
  for (const bool everything : {true, false}) {
    SoundInput in;
    in.throttle = 0.8;
    in.airspeed = everything ? 90.0 : 0.0;
    in.boost = in.stallWarning = everything;
    FlightSound s;
    double best = 1e30;
    for (int round = 0; round < 5; ++round) {
      s.set(in);
      const auto t = Clock::now();
      s.render(buffer.data(), sound::kSampleRate);
      best = std::min(best, secondsSince(t));
    }
    std::printf("%-20s: %8.2f ms a second of sound (%.2f %% of a core)\n",
                everything ? "everything sounding" : "the engine alone", best * 1e3, best * 100.0);
  }
  std::printf("%-20s: %8.2f ms (nothing is made)\n", "sound off", 0.0);
}

// Throughput of the tile builder with 1, 2, ... worker threads (where this runtime has threads):
// tiles a second from the first submit to the last collected, best of 3, for classic's cheap
// tiles and continents' dear ones; scaling is tiles/s against N x one worker's.
void benchThroughput(int n, int tiles) {
  using namespace sky;
#ifdef SKYSCAPE_BENCH_MOST_WORKERS  // the threaded page's build: as many as its pool holds
  const int most = SKYSCAPE_BENCH_MOST_WORKERS;
#else
  const int most = static_cast<int>(std::max(2u, std::thread::hardware_concurrency()));
#endif
  std::printf("== throughput: tile builder, %d x %d vertices a tile, %u hardware threads\n", n, n,
              std::thread::hardware_concurrency());
  for (const TerrainPreset preset : {TerrainPreset::Classic, TerrainPreset::Continents}) {
    TerrainParams tp;
    tp.preset = preset;
    auto shared = std::make_shared<const Terrain>(42, tp);
    const int count = preset == TerrainPreset::Classic ? tiles * 80 : tiles * 4;
    double oneWorker = 0.0;
    for (int workers = 1; workers <= most; ++workers) {
      double best = 0.0;
      for (int round = 0; round < 3; ++round) {
        TileBuilder builder(shared, workers);
        const auto t = Clock::now();
        for (int i = 0; i < count; ++i) builder.submit({0, (i * 977) % 7800 - 3900, (i * 613) % 7800 - 3900});
        int done = 0;
        while (done < count) {
          done += static_cast<int>(builder.collect().size());
          std::this_thread::sleep_for(std::chrono::microseconds(200));  // leave the cores to the workers
        }
        best = std::max(best, count / secondsSince(t));
      }
      if (workers == 1) oneWorker = best;
      std::printf("%-10s %d worker%s : %8.0f tiles/s (x%.2f one worker's; %.2f of %d x)\n", terrainPresetName(preset),
                  workers, workers == 1 ? " " : "s", best, best / oneWorker, best / (oneWorker * workers), workers);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sky;
  // `--throughput`: only the tile builder's throughput (the threaded page's build, under Node).
  const bool throughputOnly = argc > 1 && std::string(argv[1]) == "--throughput";
  // `--sound`: only the sound's synthesis.
  if (argc > 1 && std::string(argv[1]) == "--sound") {
    benchSound();
    return 0;
  }
  const int tiles = argc > 1 && !throughputOnly ? std::max(1, std::atoi(argv[1])) : 24;
  const Terrain terrain(42);
  const int n = terrain.params().cellsPerTile + 1;
  if (throughputOnly) {
    if (!SKYSCAPE_HAS_THREADS) {
      std::printf("FAIL: --throughput needs a build with threads\n");
      return 1;
    }
    benchThroughput(n, tiles);
    return 0;
  }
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

  // Interleave rounds so drift in machine speed hits all alike; keep the best of each. The
  // design and every path at levels 0, 3 and 6 (classic evaluates all its octaves at each).
  const design::DesignTerrain original(42, terrain.params());
  std::vector<SimdPath> paths;
  for (const SimdPath p : {SimdPath::Scalar, SimdPath::Sse2, SimdPath::Avx2, SimdPath::Simd128}) {
    if (simdPathAvailable(p)) paths.push_back(p);
  }
  const int levels[] = {0, 3, 6};
  constexpr int kLevels = 3;
  const auto keysAt = [&](int level) {
    std::vector<TileKey> at;
    for (const TileKey& k : keys) at.push_back({level, k.x, k.z});
    return at;
  };
  double bestA[kLevels], bestR = 1e30;
  std::vector<std::array<double, kLevels>> bestPath(paths.size());
  for (int l = 0; l < kLevels; ++l) {
    bestA[l] = 1e30;
    for (auto& b : bestPath) b[l] = 1e30;
  }
  TileMesh mesh;
  for (int round = 0; round < 5; ++round) {
    for (int l = 0; l < kLevels; ++l) {
      const std::vector<TileKey> at = keysAt(levels[l]);
      auto t = Clock::now();
      for (const TileKey& k : at) original.buildChunk(k, mesh);
      bestA[l] = std::min(bestA[l], secondsSince(t));
      for (std::size_t p = 0; p < paths.size(); ++p) {
        t = Clock::now();
        for (const TileKey& k : at) terrain.buildTile(k, mesh, scratch, paths[p]);
        bestPath[p][l] = std::min(bestPath[p][l], secondsSince(t));
      }
    }
    if (round < 3) {  // the slow per-point reference: level 0 only
      const auto t = Clock::now();
      for (const TileKey& k : keys) reference::buildTile(terrain, k, mesh);
      bestR = std::min(bestR, secondsSince(t));
    }
  }
  const auto ns = [&](double seconds) { return seconds * 1e9 / (tiles * verticesPerTile); };
  std::printf("== classic, one thread: ns/vertex (height + normal + colour), and x the design's speed at the level\n");
  std::printf("%-26s %18s %18s %18s\n", "", "level 0", "level 3", "level 6");
  std::printf("%-26s", "(a) original design");
  for (int l = 0; l < kLevels; ++l) std::printf(" %9.1f         ", ns(bestA[l]));
  std::printf("  (float Perlin + table, 4 normal queries, colour)\n");
  for (std::size_t p = 0; p < paths.size(); ++p) {
    std::printf("(b) skyscape %-13s", simdPathName(paths[p]));
    for (int l = 0; l < kLevels; ++l) std::printf(" %9.1f (x%5.1f)", ns(bestPath[p][l]), bestA[l] / bestPath[p][l]);
    std::printf("%s\n", paths[p] == bestSimdPath() ? "  <- used" : "");
  }
  const double bestB = bestPath.back()[0];  // the fastest path, level 0
  for (std::size_t p = 0; p < paths.size(); ++p) {
    if (paths[p] == bestSimdPath()) {
      std::printf("speed-up a/b        : %8.1fx (%s against the design's algorithm, level 0)\n", bestA[0] / bestPath[p][0],
                  simdPathName(paths[p]));
      std::printf("speed-up of SIMD    : %8.2fx (%s against scalar, level 0)\n", bestPath[0][0] / bestPath[p][0],
                  simdPathName(paths[p]));
    }
  }
  std::printf("(r) per-point double: %8.1f ns/vertex (our noise, the design's structure; x%.1f slower than scalar (b))\n",
              ns(bestR), bestR / bestPath[0][0]);

  TerrainParams continentsParams;
  continentsParams.preset = TerrainPreset::Continents;
  const Terrain continents(42, continentsParams);
  std::vector<TileKey> spread;
  for (int i = 0; i < tiles; ++i) spread.push_back({0, (i * 977) % 7800 - 3900, (i * 613) % 7800 - 3900});
  // Coarse levels evaluate fewer detail octaves (Continents::detailOctavesAt): the tiles of
  // levels 3 and 6 that hold the same places. Every path, interleaved rounds, the best of each.
  std::vector<TileKey> continentsKeys[kLevels];
  for (int l = 0; l < kLevels; ++l) {
    for (const TileKey& k : spread) {
      const glm::dvec3 o = tileOrigin(continents.params(), k);
      continentsKeys[l].push_back(tileAt(continents.params(), o.x, o.z, levels[l]));
    }
  }
  std::vector<std::array<double, kLevels>> bestC(paths.size());
  for (auto& b : bestC) b.fill(1e30);
  double slowestTile = 0.0;
  for (int round = 0; round < 3; ++round) {
    for (int l = 0; l < kLevels; ++l) {
      for (std::size_t p = 0; p < paths.size(); ++p) {
        double total = 0.0, slowest = 0.0;
        for (const TileKey& k : continentsKeys[l]) {
          const auto t = Clock::now();
          continents.buildTile(k, mesh, scratch, paths[p]);
          const double s = secondsSince(t);
          total += s;
          slowest = std::max(slowest, s);
        }
        if (total < bestC[p][l]) {
          bestC[p][l] = total;
          if (l == 0 && paths[p] == bestSimdPath()) slowestTile = slowest;
        }
      }
    }
  }
  std::printf("== continents (--terrain continents), one thread: ns/vertex, and x the design's speed at the level\n");
  std::printf("%-26s %18s %18s %18s\n", "", "level 0", "level 3", "level 6");
  std::printf("%-26s", "detail octaves");
  for (int l = 0; l < kLevels; ++l) std::printf(" %9d         ", Continents::detailOctavesAt(levels[l]));
  std::printf("\n");
  for (std::size_t p = 0; p < paths.size(); ++p) {
    std::printf("(c) continents %-11s", simdPathName(paths[p]));
    for (int l = 0; l < kLevels; ++l) std::printf(" %9.1f (x%5.2f)", ns(bestC[p][l]), bestA[l] / bestC[p][l]);
    std::printf("%s\n", paths[p] == bestSimdPath() ? "  <- used" : "");
  }
  for (std::size_t p = 0; p < paths.size(); ++p) {
    if (paths[p] != bestSimdPath()) continue;
    std::printf("speed-up of SIMD    : %8.2fx (%s against scalar, continents level 0; slowest tile %.1f ns/vertex, in a range)\n",
                bestC[0][0] / bestC[p][0], simdPathName(paths[p]), slowestTile * 1e9 / verticesPerTile);
    std::printf("cost c/b            : %8.1fx (continents against classic, %s, level 0)\n", bestC[p][0] / bestB,
                simdPathName(paths[p]));
  }

  // The erosion filter's cost (--erosion on): the same tiles with and without it, in the fastest
  // path, interleaved rounds, the best of each. Cold: each tile alone (the corners' memo emptied
  // and the lattices forgotten before it, as the spread tiles share none). In a sweep: a block of 6 x 6 neighbouring tiles in a
  // range, row by row, as a flight's ring of new tiles meets the tiles built before it (the memo
  // emptied and the lattices forgotten before each block).
  TerrainParams erodedParams = continentsParams;
  erodedParams.erosion = true;
  const Terrain eroded(42, erodedParams);
  constexpr int kSweep = 6;
  std::vector<TileKey> sweepKeys[kLevels];
  for (int l = 0; l < kLevels; ++l) {
    const TileKey corner = tileAt(continents.params(), 20000.0, -31000.0, levels[l]);
    for (int r = 0; r < kSweep; ++r) {
      for (int c = 0; c < kSweep; ++c) sweepKeys[l].push_back({corner.level, corner.x + c, corner.z + r});
    }
  }
  std::array<double, kLevels> bestOff, bestOn, bestSweepOff, bestSweepOn;
  for (auto* b : {&bestOff, &bestOn, &bestSweepOff, &bestSweepOn}) b->fill(1e30);
  for (int round = 0; round < 7; ++round) {  // more rounds than above: the ratio is the figure
    for (int l = 0; l < kLevels; ++l) {
      for (const Terrain* t : {&continents, &eroded}) {
        auto start = Clock::now();
        for (const TileKey& k : continentsKeys[l]) {
          scratch.erosionCorners.clear();
          scratch.erosionGrid.forget();
          t->buildTile(k, mesh, scratch);
        }
        double& best = t == &eroded ? bestOn[l] : bestOff[l];
        best = std::min(best, secondsSince(start));
        scratch.erosionCorners.clear();
        scratch.erosionGrid.forget();
        start = Clock::now();
        for (const TileKey& k : sweepKeys[l]) t->buildTile(k, mesh, scratch);
        double& sweep = t == &eroded ? bestSweepOn[l] : bestSweepOff[l];
        sweep = std::min(sweep, secondsSince(start));
      }
    }
  }
  const auto nsSweep = [&](double seconds) { return seconds * 1e9 / (kSweep * kSweep * verticesPerTile); };
  std::printf("== erosion (--erosion on), continents, %s, one thread: ns/vertex\n", simdPathName(bestSimdPath()));
  std::printf("%-26s %18s %18s %18s\n", "", "level 0", "level 3", "level 6");
  std::printf("%-26s", "erosion octaves");
  for (int l = 0; l < kLevels; ++l) std::printf(" %9d         ", Erosion::octavesFor(Continents::detailOctavesAt(levels[l])));
  std::printf("\n%-26s", "(e) erosion off");
  for (int l = 0; l < kLevels; ++l) std::printf(" %9.1f         ", ns(bestOff[l]));
  std::printf("\n%-26s", "(e) erosion on, cold");
  for (int l = 0; l < kLevels; ++l) std::printf(" %9.1f (x%5.2f)", ns(bestOn[l]), bestOn[l] / bestOff[l]);
  std::printf("\n%-26s", "(e) off, in a sweep");
  for (int l = 0; l < kLevels; ++l) std::printf(" %9.1f         ", nsSweep(bestSweepOff[l]));
  std::printf("\n%-26s", "(e) on, in a sweep");
  for (int l = 0; l < kLevels; ++l) std::printf(" %9.1f (x%5.2f)", nsSweep(bestSweepOn[l]), bestSweepOn[l] / bestSweepOff[l]);
  std::printf("\n");

  if (SKYSCAPE_HAS_THREADS) {
    benchThroughput(n, tiles);
  } else {
    std::printf("throughput          : %8.0f tiles/s on the main thread (no threads in this runtime; %s)\n", tiles / bestB,
                simdPathName(paths.back()));
  }
  benchForests();
  benchAirfields();
  benchMap();
  benchSound();
  benchLevelOfDetail(terrain.params());
  return 0;
}
