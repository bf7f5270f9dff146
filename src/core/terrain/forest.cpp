#include "core/terrain/forest.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/math/cell_hash.h"

namespace sky {

namespace {

constexpr float kTwoPi = 6.28318530718f;

float smooth(float from, float to, float v) {
  const float t = std::clamp((v - from) / (to - from), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Height of the plane through the centre with normal n, at (dx, dz) from it.
float onPlane(float height, const glm::vec3& n, float dx, float dz) {
  const float ny = std::max(n.y, 0.2f);
  return height - (n.x * dx + n.z * dz) / ny;
}

std::int64_t floorCell(double v, double cell) { return static_cast<std::int64_t>(std::floor(v / cell)); }

}  // namespace

double forestCell(const TerrainParams& params) { return 2.0 * params.cellSize; }

float forestDensity(TerrainPreset preset, float h, float steepness, float moisture) {
  if (preset == TerrainPreset::Classic) {
    return smooth(4.0f, 7.0f, h) * (1.0f - smooth(20.0f, 26.0f, h)) * (1.0f - smooth(0.08f, 0.16f, steepness));
  }
  const float wet = smooth(0.42f, 0.75f, moisture);
  const float treeLine = 1500.0f + 300.0f * moisture;  // terrain_colour.cpp's
  const float below = 1.0f - smooth(treeLine - 400.0f, treeLine, h);
  const float beachTop = 2.0f + 3.0f * (1.0f - moisture);  // terrain_colour.cpp's beach
  const float inland = smooth(beachTop + 1.0f, beachTop + 4.0f, h);
  // The colours show rock from about rockSlope (terrain_colour.cpp): the soil goes before it.
  const float rockSlope = 0.17f - 0.06f * smooth(1000.0f, 2500.0f, h);
  const float soil = 1.0f - smooth(rockSlope - 0.07f, rockSlope - 0.01f, steepness);
  return wet * below * inland * soil;
}

bool treeOfCell(std::uint32_t seed, TerrainPreset preset, float cell, std::int64_t cx, std::int64_t cz, const ForestGround& g,
                Tree& out) {
  const float density = forestDensity(preset, g.height, 1.0f - g.normal.y, g.moisture);
  if (density <= 0.0f) return false;
  CellHash hash(seed, cx, cz);
  if (hash.unit() >= 0.9f * density) return false;
  // Anywhere in the middle 70 % of the cell, so neighbours' crowns seldom meet trunk to trunk.
  const float dx = (hash.unit() - 0.5f) * 0.7f * cell, dz = (hash.unit() - 0.5f) * 0.7f * cell;
  // Conifers high up and where it is wet, broadleaves low and drier; classic's hills mixed.
  float conifer = 0.5f;
  if (preset == TerrainPreset::Continents) {
    conifer = std::clamp(0.2f + 0.65f * smooth(500.0f, 1300.0f, g.height) + 0.5f * (g.moisture - 0.65f), 0.05f, 0.95f);
  }
  out.kind = hash.unit() < conifer ? TreeKind::Conifer : TreeKind::Broadleaf;
  // Thinner woods and the tree line grow smaller trees; classic's hills are tens of metres high.
  float scale = (0.65f + 0.35f * density) * (0.75f + 0.5f * hash.unit());
  if (preset == TerrainPreset::Continents) {
    const float treeLine = 1500.0f + 300.0f * g.moisture;
    scale *= 1.0f - 0.45f * smooth(treeLine - 600.0f, treeLine, g.height);
  } else {
    scale *= 0.5f;
  }
  const bool isConifer = out.kind == TreeKind::Conifer;
  out.height = std::min((isConifer ? 22.0f : 16.0f) * scale, forest::kTallest);
  out.radius = std::min(out.height * (isConifer ? 0.24f : 0.38f) * (0.85f + 0.3f * hash.unit()), forest::kWidest * cell);
  out.yaw = hash.unit() * kTwoPi;
  out.tint = static_cast<std::uint8_t>(hash.next() >> 56);
  out.x = dx;
  out.z = dz;
  out.base = onPlane(g.height, g.normal, dx, dz) - forest::kSink;
  out.coarseBase = onPlane(g.coarseHeight, g.coarseNormal, dx, dz) - forest::kSink;
  return true;
}

void plantTrees(std::uint32_t seed, const TerrainParams& params, TileMesh& mesh) {
  mesh.trees.clear();
  const int cells = params.cellsPerTile;
  if (mesh.key.level != 0 || cells % 2 != 0 || mesh.vertices.empty()) return;
  const int n = cells + 1;
  const std::int64_t perTile = cells / 2;
  for (int j = 0; j < cells / 2; ++j) {
    for (int i = 0; i < cells / 2; ++i) {
      const TerrainVertex& v = mesh.vertices[static_cast<std::size_t>(2 * j + 1) * n + (2 * i + 1)];
      ForestGround g;
      g.height = v.py;
      g.normal = {v.nx, v.ny, v.nz};
      g.moisture = static_cast<float>(v.a) / 255.0f;
      g.coarseHeight = v.coarseHeight;
      g.coarseNormal = {v.coarseNx, std::sqrt(std::max(1.0f - v.coarseNx * v.coarseNx - v.coarseNz * v.coarseNz, 0.0f)),
                        v.coarseNz};
      Tree t;
      if (!treeOfCell(seed, params.preset, static_cast<float>(forestCell(params)), mesh.key.x * perTile + i, mesh.key.z * perTile + j, g, t)) continue;
      t.x += v.px;
      t.z += v.pz;
      mesh.trees.push_back(t);
    }
  }
}

bool treeContains(const Tree& t, const glm::dvec3& p, double margin) {
  const double h = t.height, y = p.y;
  if (y < -margin || y > h + margin) return false;
  const double across = std::sqrt(p.x * p.x + p.z * p.z);
  const bool conifer = t.kind == TreeKind::Conifer;
  const double trunkTop = conifer ? h : forest::kBroadleafCrownCentre * h;  // through the crown
  if (y <= trunkTop + margin && across <= forest::kTrunkRadius * h + margin) return true;
  if (conifer) {
    const double foot = forest::kConiferCrownFoot * h;
    if (y < foot - margin) return false;
    const double r = t.radius * std::clamp((h - y) / (h - foot), 0.0, 1.0);  // a cone
    return across <= r + margin;
  }
  const double cy = forest::kBroadleafCrownCentre * h, half = forest::kBroadleafCrownHalf * h;
  const double u = across / (t.radius + margin), v = (y - cy) / (half + margin);  // an ellipsoid
  return u * u + v * v <= 1.0;
}

Forest::Forest(std::shared_ptr<const Terrain> terrain) : terrain_(std::move(terrain)), cell_(forestCell(terrain_->params())) {}

bool Forest::treeOfCell(std::int64_t cx, std::int64_t cz, WorldTree& out) const {
  const TileKey key{0, cx, cz};
  auto found = cells_.find(key);
  if (found == cells_.end()) {
    if (cells_.size() > 65536) cells_.clear();  // a long flight: keep the memory bounded
    Cell c;
    const double x = (static_cast<double>(cx) + 0.5) * cell_, z = (static_cast<double>(cz) + 0.5) * cell_;
    // The centre as a tile's vertex has it (terrain.cpp): height and normal from the finest
    // level's sample, the moisture kept in a byte.
    ForestGround g;
    const NoiseSample ground = terrain_->sample(x, z);
    g.height = static_cast<float>(ground.value);
    // Terrain::normalAt's normal, from the same sample.
    g.normal = glm::normalize(glm::vec3(static_cast<float>(-ground.ddx), 1.0f, static_cast<float>(-ground.ddz)));
    const float m = std::clamp(static_cast<float>(terrain_->moistureAt(x, z)), 0.0f, 1.0f);
    g.moisture = static_cast<float>(static_cast<std::uint8_t>(m * 255.0f + 0.5f)) / 255.0f;
    g.coarseHeight = g.height;
    g.coarseNormal = g.normal;
    c.has = sky::treeOfCell(terrain_->seed(), terrain_->params().preset, static_cast<float>(cell_), cx, cz, g, c.tree.tree);
    c.tree.foot = glm::dvec3(x + c.tree.tree.x, c.tree.tree.base, z + c.tree.tree.z);
    found = cells_.emplace(key, c).first;
  }
  if (!found->second.has) return false;
  out = found->second.tree;
  return true;
}

void Forest::treesNear(double x, double z, double radius, std::vector<WorldTree>& out) const {
  out.clear();
  const double reach = radius + cell_;
  for (std::int64_t cz = floorCell(z - reach, cell_); cz <= floorCell(z + reach, cell_); ++cz) {
    for (std::int64_t cx = floorCell(x - reach, cell_); cx <= floorCell(x + reach, cell_); ++cx) {
      const double ox = (static_cast<double>(cx) + 0.5) * cell_ - x, oz = (static_cast<double>(cz) + 0.5) * cell_ - z;
      if (ox * ox + oz * oz > reach * reach) continue;
      WorldTree t;
      if (treeOfCell(cx, cz, t)) out.push_back(t);
    }
  }
}

bool Forest::hit(const glm::dvec3& p, double margin) const {
  // A crown reaches at most 0.35 + kWidest cells from its cell's centre: the cells around are enough
  // for margins up to a quarter of a cell.
  const std::int64_t cx = floorCell(p.x, cell_), cz = floorCell(p.z, cell_);
  for (std::int64_t z = cz - 1; z <= cz + 1; ++z) {
    for (std::int64_t x = cx - 1; x <= cx + 1; ++x) {
      WorldTree t;
      if (!treeOfCell(x, z, t)) continue;
      if (treeContains(t.tree, p - t.foot, margin)) return true;
    }
  }
  return false;
}

}  // namespace sky
