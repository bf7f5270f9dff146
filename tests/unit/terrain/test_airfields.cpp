// The airfields (core/terrain/airfields.h): a golden hash of the placement (the same natively and
// in WebAssembly), every one on land flat enough and none overlapping another, the ground under
// the runway levelled by the height function at every level, joining the land without a step,
// the tiles agreeing with it, no tree in the clearing, and the runways' lights where a night
// approach looks for them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/flight/flight_model.h"
#include "core/terrain/airfields.h"
#include "core/terrain/forest.h"
#include "core/terrain/runway_lights.h"
#include "core/terrain/terrain.h"
#include "core/math/fnv.h"

namespace sky {
namespace {

TerrainParams fieldParams(bool airfields = true) {
  TerrainParams p;
  p.preset = TerrainPreset::Continents;
  p.erosion = true;
  p.airfields = airfields;
  p.trees = true;
  return p;
}

// The airfields of seed 1 in the 200 km square about the origin (100 cells).
std::vector<Airfield> fieldsAround(const Terrain& t, double half = 100000.0) {
  std::vector<Airfield> out;
  t.airfieldsNear(-half, -half, half, half, out);
  return out;
}

// The world point `u` metres along the runway and `v` across it from its centre.
glm::dvec2 onRunway(const Airfield& f, double u, double v) { return f.centre + u * f.along + v * f.across(); }

TEST(Airfields, GoldenHashIsIdenticalOnEveryTarget) {
  const Terrain terrain(1, fieldParams());
  const std::vector<Airfield> fields = fieldsAround(terrain);
  std::uint64_t h = kFnvStart;
  for (const Airfield& f : fields) {
    const std::string name = airfieldName(terrain.seed(), f) + " " + f.runwayName();
    h = fnv(h, name.data(), name.size());
    for (const double v : {f.centre.x, f.centre.y, f.along.x, f.along.y, f.length, f.width, f.elevation}) h = fnv(h, &v, sizeof v);
  }
  std::printf("airfields: %zu in 100 cells, hash %016llx\n", fields.size(), static_cast<unsigned long long>(h));
  EXPECT_EQ(fields.size(), 28u);
  EXPECT_EQ(h, 0xfb4ec83a5790e9abull);
}

TEST(Airfields, StandOnFlatLandAndNeverOverlap) {
  const Terrain levelled(1, fieldParams()), land(1, fieldParams(false));
  const std::vector<Airfield> fields = fieldsAround(levelled);
  ASSERT_GT(fields.size(), 10u);
  for (const Airfield& f : fields) {
    SCOPED_TRACE(airfieldName(1, f));
    EXPECT_GE(f.length, airfield::kShortest);
    EXPECT_LE(f.length, airfield::kLongest);
    // The land as it was, at the finest level, every 25 m over the runway and its shoulders.
    double lo = INFINITY, hi = -INFINITY;
    const double a = f.length / 2 + airfield::kShoulder, b = f.width / 2 + airfield::kShoulder;
    for (double u = -a; u <= a; u += 25.0) {
      for (double v = -b; v <= b; v += 25.0) {
        const glm::dvec2 p = onRunway(f, u, v);
        const double h = land.heightAt(p.x, p.y);
        lo = std::min(lo, h);
        hi = std::max(hi, h);
      }
    }
    EXPECT_GT(lo, 3.0) << "over the sea or the beach";
    EXPECT_LT(hi - lo, airfield::kRoughest + 12.0) << "land too rough";
    EXPECT_NEAR(f.elevation, 0.5 * (lo + hi), airfield::kRoughest);
    // In its cell, kMargin from the edges.
    EXPECT_GE(f.centre.x - f.cellX * airfield::kCell, airfield::kMargin);
    EXPECT_LE(f.centre.x - f.cellX * airfield::kCell, airfield::kCell - airfield::kMargin);
    for (const Airfield& g : fields) {
      if (&g == &f) continue;
      EXPECT_GT(glm::length(g.centre - f.centre), 2.0 * airfield::kReach) << "overlaps " << airfieldName(1, g);
    }
  }
  // Classic has none, whatever the flag says.
  TerrainParams classic = fieldParams();
  classic.preset = TerrainPreset::Classic;
  EXPECT_TRUE(fieldsAround(Terrain(1, classic), 30000.0).empty());
}

TEST(Airfields, TheGroundIsLevelledAtEveryLevelAndUntouchedBeyond) {
  const Terrain levelled(1, fieldParams()), land(1, fieldParams(false));
  const std::vector<Airfield> fields = fieldsAround(levelled, 30000.0);
  ASSERT_FALSE(fields.empty());
  for (const Airfield& f : fields) {
    SCOPED_TRACE(airfieldName(1, f));
    const double a = f.length / 2 + airfield::kShoulder, b = f.width / 2 + airfield::kShoulder;
    for (int level = 0; level <= 8; level += 2) {
      for (const double u : {-0.999 * a, -0.3 * a, 0.0, 0.77 * a, 0.999 * a}) {
        for (const double v : {-0.99 * b, 0.0, 0.5 * b, 0.99 * b}) {
          const glm::dvec2 p = onRunway(f, u, v);
          const NoiseSample s = levelled.sampleAtLevel(p.x, p.y, level);
          EXPECT_NEAR(s.value, f.elevation, 1e-9);
          EXPECT_EQ(s.ddx, 0.0);
          EXPECT_EQ(s.ddz, 0.0);
        }
      }
    }
    // Past the blend the land is as it was, bit for bit.
    for (const double d : {airfield::kBlend + 1.0, 900.0}) {
      for (const glm::dvec2 p : {onRunway(f, a + d, 0.0), onRunway(f, 0.0, -b - d), onRunway(f, -a - d, b + d)}) {
        EXPECT_EQ(levelled.heightAt(p.x, p.y), land.heightAt(p.x, p.y));
      }
    }
  }
}

TEST(Airfields, TheFlatJoinsTheLandWithoutAStep) {
  const Terrain levelled(1, fieldParams());
  const std::vector<Airfield> fields = fieldsAround(levelled, 30000.0);
  ASSERT_FALSE(fields.empty());
  double worstGradient = 0.0, steepest = 0.0;
  for (const Airfield& f : fields) {
    const double a = f.length / 2 + airfield::kShoulder, b = f.width / 2 + airfield::kShoulder;
    // Out from the flat's ends, sides and corner across the blend, 5 m at a time: the analytic
    // gradient is the heights' (C1: no crease, no step), and the slope stays gentle.
    for (double d = 0.0; d <= airfield::kBlend + 10.0; d += 5.0) {
      for (const glm::dvec2 p : {onRunway(f, a + d, 0.3 * b), onRunway(f, -0.5 * a, -b - d), onRunway(f, -a - 0.7 * d, b + 0.7 * d)}) {
        const double e = 1e-3;
        const NoiseSample s = levelled.sample(p.x, p.y);
        const double gx = (levelled.heightAt(p.x + e, p.y) - levelled.heightAt(p.x - e, p.y)) / (2 * e);
        const double gz = (levelled.heightAt(p.x, p.y + e) - levelled.heightAt(p.x, p.y - e)) / (2 * e);
        worstGradient = std::max({worstGradient, std::fabs(gx - s.ddx), std::fabs(gz - s.ddz)});
        steepest = std::max(steepest, std::hypot(s.ddx, s.ddz));
      }
    }
  }
  std::printf("blend: gradient within %.2g of the heights', steepest %.2f\n", worstGradient, steepest);
  EXPECT_LT(worstGradient, 2e-3);
  EXPECT_LT(steepest, 0.6);
}

TEST(Airfields, TilesAndGridsAgreeWithTheHeightFunction) {
  const Terrain t(1, fieldParams());
  const std::vector<Airfield> fields = fieldsAround(t, 30000.0);
  ASSERT_FALSE(fields.empty());
  const Airfield& f = fields.front();
  const int n = t.params().cellsPerTile + 1;
  TileScratch scratch;
  for (const int level : {0, 1, 3, 5}) {
    SCOPED_TRACE(level);
    // The tile under the runway's threshold: it holds the flat, the blend and the land.
    const glm::dvec2 end = onRunway(f, f.length / 2, 0.0);
    const TileKey key = tileAt(t.params(), end.x, end.y, level);
    TileMesh m;
    t.buildTile(key, m, scratch);
    const double step = tileSize(t.params(), level) / t.params().cellsPerTile;
    int flat = 0;
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        const TerrainVertex& v = m.vertices[static_cast<std::size_t>(r) * n + c];
        const double x = m.origin.x + c * step, z = m.origin.z + r * step;
        ASSERT_EQ(v.py, static_cast<float>(t.sampleAtLevel(x, z, level).value)) << c << "," << r;
        if (c % 2 == 0 && r % 2 == 0) {
          ASSERT_EQ(v.coarseHeight, static_cast<float>(t.sampleAtLevel(x, z, level + 1).value));
        }
        flat += v.py == static_cast<float>(f.elevation);
      }
    }
    EXPECT_GT(flat, 0);
    // A grid over the same tile has its heights too.
    std::vector<double> grid;
    t.sampleGrid(m.origin.x, m.origin.z, step, n, n, level, grid, scratch);
    for (std::size_t i = 0; i < grid.size(); ++i) ASSERT_EQ(static_cast<float>(grid[i]), m.vertices[i].py) << i;
  }
}

TEST(Airfields, NoTreeGrowsInTheClearing) {
  const auto t = std::make_shared<const Terrain>(1, fieldParams());
  const std::vector<Airfield> fields = fieldsAround(*t, 30000.0);
  ASSERT_FALSE(fields.empty());
  const Forest forest(t);
  for (const Airfield& f : fields) {
    SCOPED_TRACE(airfieldName(1, f));
    // The finest tiles along the runway, and a flight's queries there.
    TileScratch scratch;
    for (double u = -f.length / 2; u <= f.length / 2; u += 100.0) {
      const glm::dvec2 p = onRunway(f, u, 0.0);
      TileMesh m;
      t->buildTile(tileAt(t->params(), p.x, p.y), m, scratch);
      plantTrees(t->seed(), t->params(), m);
      for (const Tree& tree : m.trees) {
        EXPECT_FALSE(inClearing(f, m.origin.x + tree.x, m.origin.z + tree.z)) << "a tree on the airfield";
      }
      std::vector<WorldTree> near;
      forest.treesNear(p.x, p.y, 60.0, near);
      EXPECT_TRUE(near.empty());
    }
    EXPECT_EQ(t->moistureAt(f.centre.x, f.centre.y), 0.0);
  }
}

TEST(Airfields, RunwaysAreNamedByTheirHeadings) {
  Airfield f;
  f.headingDegrees = 92;
  EXPECT_EQ(f.runwayName(), "09/27");
  f.headingDegrees = 3;  // nearly north: the other end faces 180
  EXPECT_EQ(f.runwayName(), "18/36");
  f.headingDegrees = 176;
  EXPECT_EQ(f.runwayName(), "18/36");
  f.headingDegrees = 44;
  EXPECT_EQ(f.runwayName(), "04/22");
  const Terrain t(1, fieldParams());
  for (const Airfield& g : fieldsAround(t, 30000.0)) {
    const std::string name = airfieldName(1, g);
    EXPECT_GE(name.size(), 4u);
    EXPECT_TRUE(name[0] >= 'A' && name[0] <= 'Z') << name;
    // The runway points along its heading: north is -z, east +x.
    const double heading = std::atan2(g.along.x, -g.along.y) * 180.0 / 3.14159265358979;
    EXPECT_NEAR(heading, g.headingDegrees, 1e-6);
  }
}

// The map's start (lineUp): on the centre line just past a threshold, on the levelled ground,
// facing along the runway; from there the aero model stands still without a stall warning, and
// on full power with the stick back from 30 m/s it takes off before the runway ends.
TEST(Airfields, ALinedUpStartTakesOffAlongTheRunway) {
  const Terrain t(1, fieldParams());
  const std::vector<Airfield> fields = fieldsAround(t, 30000.0);
  ASSERT_FALSE(fields.empty());
  for (const Airfield& f : fields) {
    const RunwayStart s = lineUp(f);
    const RunwayPlace place = runwayPlace(f, s.wheels.x, s.wheels.z);
    EXPECT_TRUE(place.paved);
    EXPECT_NEAR(place.across, 0.0, 1e-9);
    EXPECT_NEAR(place.along, -(0.5 * f.length - kLineUpInset), 1e-6);
    EXPECT_NEAR(t.heightAt(s.wheels.x, s.wheels.z), f.elevation, 1e-6) << "not on the levelled ground";
    EXPECT_NEAR(std::cos(s.headingRadians), f.along.x, 1e-12);
    EXPECT_NEAR(std::sin(s.headingRadians), f.along.y, 1e-12);

    FlightParams params;
    params.model = FlightPreset::Aero;
    FlightModel m(params);
    m.setRunways([&f](double x, double z, RunwayContact& out) {
      const RunwayPlace p = runwayPlace(f, x, z);
      out = {f.centre, std::abs(p.across), p.paved};
      return p.flat;
    });
    const GroundQuery ground = [&t](double x, double z) { return t.heightAt(x, z); };
    m.park(s.wheels, s.headingRadians);
    for (int i = 0; i < 120; ++i) m.step(FlightInput{}, 1.0 / 120.0, ground);
    EXPECT_TRUE(m.state().onGround);
    EXPECT_LT(m.state().speed, 0.01);
    EXPECT_FALSE(m.state().stallWarning) << "the horn sounds standing on the runway";
    double rolled = -1.0;
    for (int i = 0; i < 120 * 60 && rolled < 0.0; ++i) {
      FlightInput in;
      in.lever = 1.0;
      in.pitch = m.state().speed > 30.0 ? 0.4 : 0.0;
      m.step(in, 1.0 / 120.0, ground);
      if (m.state().onGround) EXPECT_FALSE(m.state().stallWarning);
      if (!m.state().onGround) rolled = glm::dot(glm::dvec2(m.state().position.x, m.state().position.z) - f.centre, f.along);
    }
    EXPECT_FALSE(m.crashed()) << airfieldName(1, f);
    EXPECT_GT(rolled, -0.5 * f.length) << "no take-off";
    EXPECT_LT(rolled, 0.5 * f.length) << airfieldName(1, f) << ": it needed more than the runway";
  }
}

TEST(Airfields, LightsLineTheRunwayAndLeadToItsEnds) {
  const Terrain t(1, fieldParams());
  const std::vector<Airfield> fields = fieldsAround(t, 30000.0);
  ASSERT_FALSE(fields.empty());
  const Airfield& f = fields.front();
  std::vector<RunwayLight> lights;
  runwayLights(f, t, lights);
  int edge = 0, threshold = 0, approach = 0, flashing = 0;
  const double halfLength = f.length / 2, halfWidth = f.width / 2;
  for (const RunwayLight& l : lights) {
    const glm::dvec2 d = glm::dvec2(l.position.x, l.position.z) - f.centre;
    const double u = glm::dot(d, f.along), v = glm::dot(d, f.across());
    // Every light stands on or above the ground, none on the runway's asphalt.
    EXPECT_GE(l.position.y, t.heightAt(l.position.x, l.position.z) + 0.3);
    EXPECT_FALSE(std::abs(u) < halfLength && std::abs(v) < halfWidth) << u << ", " << v;
    if (l.flash >= 0.0f) ++flashing;
    if (std::abs(u) <= halfLength + 1e-6) {
      ++edge;
      EXPECT_NEAR(std::abs(v), halfWidth + runway_light::kEdgeOutside, 1e-6);
      EXPECT_NEAR(l.position.y, f.elevation + runway_light::kHeight, 1e-9);
    } else if (std::abs(u) <= halfLength + 2.0) {
      ++threshold;
      EXPECT_GT(l.colour.g, l.colour.r) << "thresholds are green";
    } else {
      ++approach;
      EXPECT_LE(std::abs(u), halfLength + runway_light::kApproachLength + 1e-6);
      EXPECT_LE(std::abs(v), 7 * 2.5 + 1e-6);
    }
  }
  // Both edges every 60 m or less, both ends every 3 m or less, 15 bars at each end.
  EXPECT_GE(edge, 2 * static_cast<int>(std::ceil(f.length / runway_light::kEdgeSpacing) + 1));
  EXPECT_GE(threshold, 2 * static_cast<int>(std::ceil(f.width / runway_light::kThresholdSpacing) + 1));
  EXPECT_EQ(flashing, 2 * 15);
  EXPECT_GT(approach, 2 * 15 * 5);
  // The set near the camera is made again only when its airfields change.
  RunwayLights set;
  EXPECT_EQ(set.of(fields, t).size(), [&] {
    std::vector<RunwayLight> all;
    for (const Airfield& g : fields) runwayLights(g, t, all);
    return all.size();
  }());
  set.of(fields, t);
  EXPECT_EQ(set.builds(), 1);
  // A cell's airfield moved (another world): made again.
  std::vector<Airfield> moved = fields;
  moved.front().centre.x += 10.0;
  set.of(moved, t);
  EXPECT_EQ(set.builds(), 2);
  EXPECT_TRUE(set.of({}, t).empty());
  EXPECT_EQ(set.builds(), 3);
}

}  // namespace
}  // namespace sky
