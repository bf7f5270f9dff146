// The quadtree level-of-detail selection: what it draws covers the view once, neighbours differ
// by at most one level and meet without cracks once morphed, the frustum and the readiness of
// nodes are obeyed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/math/camera.h"
#include "core/terrain/lod_selection.h"

namespace sky {
namespace {

const TerrainParams kParams;
const LodParams kLod;

LodQuery query(const glm::dvec3& eye, double eyeHeight, double view, int finestReady = 0) {
  LodQuery q;
  q.eye = eye;
  q.eyeHeight = eyeHeight;
  q.viewMetres = view;
  q.ready = [finestReady](const TileKey& k, float& lo, float& hi) {
    lo = -100.0f;
    hi = 600.0f;
    return k.level >= finestReady;
  };
  return q;
}

using Drawn = std::unordered_map<TileKey, DrawPatch, TileKeyHash>;

Drawn byKey(const LodSelection& s) {
  Drawn out;
  for (const DrawPatch& p : s.draw) EXPECT_TRUE(out.emplace(p.key, p).second) << "drawn twice";
  return out;
}

// The drawn patches that hold world point (x, z).
std::vector<DrawPatch> covering(const Drawn& drawn, double x, double z) {
  std::vector<DrawPatch> out;
  for (int level = 0; level < 20; ++level) {
    const auto it = drawn.find(tileAt(kParams, x, z, level));
    if (it != drawn.end()) out.push_back(it->second);
  }
  return out;
}

// Every sample point of the view disc is covered by exactly one drawn patch.
void expectCoversOnce(const Drawn& drawn, const glm::dvec3& eye, double eyeHeight, double view, double step) {
  int points = 0;
  for (double dz = -view; dz <= view; dz += step) {
    for (double dx = -view; dx <= view; dx += step) {
      if (dx * dx + dz * dz + eyeHeight * eyeHeight > view * view) continue;
      ++points;
      const std::size_t n = covering(drawn, eye.x + dx, eye.z + dz).size();
      ASSERT_EQ(n, 1u) << "at " << eye.x + dx << "," << eye.z + dz << (n == 0 ? ": a hole" : ": an overlap");
    }
  }
  EXPECT_GT(points, 100);
}

// The height of vertex (c, r) of a patch after the shader's morph: heightAt and the coarse rule.
double morphedHeight(const Terrain& t, const DrawPatch& p, std::int64_t c, std::int64_t r, const glm::dvec3& eye,
                     double eyeHeight) {
  const double step = tileSize(kParams, p.key.level) / kParams.cellsPerTile;
  const glm::dvec3 o = tileOrigin(kParams, p.key);
  const auto h = [&](std::int64_t cc, std::int64_t rr) {
    return static_cast<float>(t.heightAt(o.x + static_cast<double>(cc) * step, o.z + static_cast<double>(rr) * step));
  };
  float coarse = h(c, r);
  const bool oddC = c % 2 != 0, oddR = r % 2 != 0;
  if (oddC && oddR) coarse = 0.5f * (h(c + 1, r - 1) + h(c - 1, r + 1));
  else if (oddC) coarse = 0.5f * (h(c - 1, r) + h(c + 1, r));
  else if (oddR) coarse = 0.5f * (h(c, r - 1) + h(c, r + 1));
  const float dx = static_cast<float>(o.x + static_cast<double>(c) * step - eye.x);
  const float dz = static_cast<float>(o.z + static_cast<double>(r) * step - eye.z);
  const float eh = static_cast<float>(eyeHeight);
  const float d = std::sqrt(dx * dx + dz * dz + eh * eh);
  const float k = std::clamp((d - p.morphStart) / (p.morphEnd - p.morphStart), 0.0f, 1.0f);
  return h(c, r) * (1.0f - k) + coarse * k;  // GLSL mix()
}

struct Eye {
  glm::dvec3 position;
  double height;  // above the ground under it
};
const Eye kEyes[] = {{{10.0, 300.0, 20.0}, 250.0}, {{-5000.5, 80.0, 3000.25}, 20.0}, {{123456.0, 3000.0, -98765.0}, 2900.0}};

TEST(LodSelection, RangesAndMorphRanges) {
  EXPECT_EQ(lodRange(kLod, -1), 0.0);
  EXPECT_EQ(lodRange(kLod, 0), 1024.0);
  EXPECT_EQ(lodRange(kLod, 3), 8192.0);
  EXPECT_EQ(lodTopLevel(kLod, 1000.0), 0);
  EXPECT_EQ(lodTopLevel(kLod, 30000.0), 5);
  EXPECT_EQ(lodTopLevel(kLod, 100000.0), 7);
  // Neighbours stay within one level, and a finer patch is fully morphed where a coarser one
  // begins: the level-0 range spans a level-0 tile's diagonal twice, with room for the morph.
  EXPECT_GE(kLod.baseRange * (1.0 - kLod.morphFraction), 2.83 * tileSize(kParams, 0));
}

TEST(LodSelection, CoversTheViewOnceWhenAllAreReady) {
  for (const Eye& e : kEyes) {
    for (double view : {2048.0, 10000.0, 30000.0}) {
      if (e.height > 0.5 * view) continue;  // the view sees nothing of the ground
      const LodSelection s = selectLod(kParams, kLod, query(e.position, e.height, view));
      expectCoversOnce(byKey(s), e.position, e.height, view, view / 150.0 + 0.37);
      for (const DrawPatch& p : s.draw) {
        EXPECT_GE(p.morphStart, lodRange(kLod, p.key.level - 1));
        EXPECT_LT(p.morphStart, p.morphEnd);
        EXPECT_LE(p.morphEnd, lodRange(kLod, p.key.level));
      }
      // Everything drawn is wanted; coarse levels first.
      for (std::size_t i = 1; i < s.wanted.size(); ++i) EXPECT_GE(s.wanted[i - 1].level, s.wanted[i].level);
      for (const DrawPatch& p : s.draw) EXPECT_NE(std::find(s.wanted.begin(), s.wanted.end(), p.key), s.wanted.end());
    }
  }
}

TEST(LodSelection, NeighboursDifferByOneLevelAndMeetWhenMorphed) {
  const Terrain terrain(5);
  for (const Eye& e : kEyes) {
    const double view = 30000.0;
    const LodSelection s = selectLod(kParams, kLod, query(e.position, e.height, view));
    const Drawn drawn = byKey(s);
    int coarserEdges = 0;
    for (const DrawPatch& p : s.draw) {
      const double size = tileSize(kParams, p.key.level);
      const glm::dvec3 o = tileOrigin(kParams, p.key);
      const std::int64_t cells = kParams.cellsPerTile;
      // Each edge vertex (c, r), and a point just across that edge.
      for (std::int64_t i = 0; i <= cells; ++i) {
        const std::int64_t edges[4][2] = {{i, 0}, {i, cells}, {0, i}, {cells, i}};
        const double nudge[4][2] = {{0, -0.5}, {0, 0.5}, {-0.5, 0}, {0.5, 0}};
        for (int e4 = 0; e4 < 4; ++e4) {
          const std::int64_t c = edges[e4][0], r = edges[e4][1];
          const double x = o.x + size * static_cast<double>(c) / cells, z = o.z + size * static_cast<double>(r) / cells;
          const double ax = x + nudge[e4][0] + (i == cells ? -0.25 : 0.25) * (nudge[e4][0] == 0.0);
          const double az = z + nudge[e4][1] + (i == cells ? -0.25 : 0.25) * (nudge[e4][1] == 0.0);
          const std::vector<DrawPatch> across = covering(drawn, ax, az);
          if (across.empty()) continue;  // the view's outer edge
          ASSERT_EQ(across.size(), 1u);
          const DrawPatch& q = across.front();
          ASSERT_LE(std::abs(q.key.level - p.key.level), 1) << "neighbours two levels apart";
          if (q.key.level != p.key.level + 1) continue;  // same level shares vertices; finer: its own check
          ++coarserEdges;
          // q's edge through (x, z): linear between its two nearest edge vertices, each morphed.
          const double qStep = tileSize(kParams, q.key.level) / cells;
          const glm::dvec3 qo = tileOrigin(kParams, q.key);
          const double fc = (x - qo.x) / qStep, fr = (z - qo.z) / qStep;
          const auto c0 = static_cast<std::int64_t>(std::floor(fc + 1e-9)), r0 = static_cast<std::int64_t>(std::floor(fr + 1e-9));
          const double tc = fc - static_cast<double>(c0), tr = fr - static_cast<double>(r0);
          double qHeight = morphedHeight(terrain, q, c0, r0, e.position, e.height);
          if (tc > 1e-6) qHeight += tc * (morphedHeight(terrain, q, c0 + 1, r0, e.position, e.height) - qHeight);
          if (tr > 1e-6) qHeight += tr * (morphedHeight(terrain, q, c0, r0 + 1, e.position, e.height) - qHeight);
          ASSERT_NEAR(morphedHeight(terrain, p, c, r, e.position, e.height), qHeight, 0.02)
              << "a crack at " << x << "," << z << " between levels " << p.key.level << " and " << q.key.level;
        }
      }
    }
    EXPECT_GT(coarserEdges, 100) << "the test saw level changes";
  }
}

TEST(LodSelection, TheFrustumCullsBehindAndKeepsAhead) {
  const glm::dvec3 eye(500.0, 400.0, -200.0);
  Camera camera;
  camera.position = eye;
  camera.lookAlong({1.0, -0.1, 0.0}, {0.0, 1.0, 0.0});
  camera.farPlane = 33000.0f;
  const Frustum frustum(camera.projectionMatrix() * camera.rotationViewMatrix());
  LodQuery q = query(eye, 350.0, 30000.0);
  q.frustum = &frustum;
  const LodSelection s = selectLod(kParams, kLod, q);
  const Drawn drawn = byKey(s);
  for (const DrawPatch& p : s.draw) {
    EXPECT_GT(tileOrigin(kParams, p.key).x + tileSize(kParams, p.key.level), eye.x - 1.0) << "a patch behind";
  }
  for (double ahead : {800.0, 3000.0, 12000.0, 28000.0}) {
    EXPECT_EQ(covering(drawn, eye.x + ahead, eye.z).size(), 1u) << ahead << " m ahead";
  }
  const LodSelection all = selectLod(kParams, kLod, query(eye, 350.0, 30000.0));
  EXPECT_LT(s.draw.size(), all.draw.size());
}

TEST(LodSelection, CoarseLevelsStandInUntilTheFinerAreReady) {
  for (const Eye& e : kEyes) {
    for (int finestReady : {1, 3, 5}) {
      const double view = 30000.0;
      const LodSelection s = selectLod(kParams, kLod, query(e.position, e.height, view, finestReady));
      for (const DrawPatch& p : s.draw) EXPECT_GE(p.key.level, finestReady) << "only ready patches are drawn";
      expectCoversOnce(byKey(s), e.position, e.height, view, 211.0);
      EXPECT_TRUE(s.complete) << "coarse patches cover the view";
      // The finer levels are still wanted (near enough the ground), so they get built.
      if (e.height < lodRange(kLod, 0)) {
        EXPECT_TRUE(std::any_of(s.wanted.begin(), s.wanted.end(), [](const TileKey& k) { return k.level == 0; }));
      }
    }
  }
}

TEST(LodSelection, NothingReadyDrawsNothingAndWantsTheRootsFirst) {
  LodQuery q = query({0.0, 100.0, 0.0}, 50.0, 10000.0);
  q.ready = [](const TileKey&, float&, float&) { return false; };
  const LodSelection s = selectLod(kParams, kLod, q);
  EXPECT_TRUE(s.draw.empty());
  EXPECT_FALSE(s.complete);
  // A root missing with all its descendants is a hole, even with all else ready; the root alone
  // missing is not (its children cover it); all ready is whole.
  const TileKey root = s.wanted.front();
  const auto under = [&](const TileKey& k) {
    const int up = root.level - k.level;
    return up >= 0 && (k.x >> up) == root.x && (k.z >> up) == root.z;
  };
  q.ready = [&](const TileKey& k, float& lo, float& hi) {
    lo = -50.0f;
    hi = 900.0f;
    return !under(k);
  };
  EXPECT_FALSE(selectLod(kParams, kLod, q).complete);
  q.ready = [&](const TileKey& k, float& lo, float& hi) {
    lo = -50.0f;
    hi = 900.0f;
    return k != root;
  };
  EXPECT_TRUE(selectLod(kParams, kLod, q).complete);
  q.ready = [&](const TileKey&, float& lo, float& hi) {
    lo = -50.0f;
    hi = 900.0f;
    return true;
  };
  EXPECT_TRUE(selectLod(kParams, kLod, q).complete);
  ASSERT_FALSE(s.wanted.empty());
  EXPECT_EQ(s.wanted.front().level, lodTopLevel(kLod, 10000.0));
}

}  // namespace
}  // namespace sky
