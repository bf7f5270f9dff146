#include "core/terrain/lod_selection.h"

#include <algorithm>
#include <cmath>

namespace sky {

double lodRange(const LodParams& lod, int level) { return level < 0 ? 0.0 : lod.baseRange * std::ldexp(1.0, level); }

int lodTopLevel(const LodParams& lod, double viewMetres) {
  int level = 0;
  while (lodRange(lod, level) < viewMetres && level < 30) ++level;
  return level;
}

DrawPatch lodPatch(const LodParams& lod, const TileKey& key) {
  const double end = lodRange(lod, key.level);
  const double start = end - lod.morphFraction * (end - lodRange(lod, key.level - 1));
  return {key, static_cast<float>(start), static_cast<float>(end)};
}

double lodDistance(const TerrainParams& terrain, const TileKey& key, const glm::dvec3& eye, double eyeHeight) {
  const double size = tileSize(terrain, key.level);
  const glm::dvec3 o = tileOrigin(terrain, key);
  const double dx = std::max({o.x - eye.x, 0.0, eye.x - (o.x + size)});
  const double dz = std::max({o.z - eye.z, 0.0, eye.z - (o.z + size)});
  return std::sqrt(dx * dx + dz * dz + eyeHeight * eyeHeight);
}

namespace {

class Selector {
 public:
  Selector(const TerrainParams& terrain, const LodParams& lod, const LodQuery& q) : terrain_(terrain), lod_(lod), q_(q) {}

  bool ready(const TileKey& k, float& lo, float& hi) const { return q_.ready && q_.ready(k, lo, hi); }
  bool ready(const TileKey& k) const {
    float lo, hi;
    return ready(k, lo, hi);
  }

  bool inView(const TileKey& k) const {
    if (!q_.frustum) return true;
    float lo = -200.0f, hi = 2000.0f;  // generous until the node's own heights are known
    if (ready(k, lo, hi)) {
      lo = std::min(lo, 0.0f);  // water is drawn flat at sea level
      hi = std::max(hi, 0.0f);
    }
    const float size = static_cast<float>(tileSize(terrain_, k.level));
    const glm::vec3 offset(tileOrigin(terrain_, k) - q_.eye);  // double, then float
    return q_.frustum->intersects(offset + glm::vec3(0.0f, lo, 0.0f), offset + glm::vec3(size, hi, size));
  }

  // This node covers its square: drawn when ready, else a hole in the view.
  void cover(const TileKey& k) {
    if (ready(k)) out.draw.push_back(lodPatch(lod_, k));
    else out.complete = false;
  }

  // `choosing`: no ancestor has been drawn, so this node or its descendants cover it.
  void visit(const TileKey& k, bool choosing) {
    if (!inView(k)) return;
    out.wanted.push_back(k);
    const bool split = k.level > 0 && lodDistance(terrain_, k, q_.eye, q_.eyeHeight) < lodRange(lod_, k.level - 1);
    if (!split) {
      if (choosing) cover(k);
      return;
    }
    TileKey children[4];
    bool childrenReady = true;
    for (int i = 0; i < 4; ++i) {
      children[i] = {k.level - 1, k.x * 2 + (i & 1), k.z * 2 + (i >> 1)};
      if (inView(children[i]) && !ready(children[i])) childrenReady = false;
    }
    if (choosing && !childrenReady) cover(k);  // it stands in for them
    for (const TileKey& c : children) visit(c, choosing && childrenReady);
  }

  void sortCoarseThenNear() {
    const auto distance = [&](const TileKey& k) { return lodDistance(terrain_, k, q_.eye, q_.eyeHeight); };
    const auto before = [&](const TileKey& a, const TileKey& b) {
      if (a.level != b.level) return a.level > b.level;
      const double da = distance(a), db = distance(b);
      if (da != db) return da < db;
      return a.z != b.z ? a.z < b.z : a.x < b.x;  // deterministic for equal distances
    };
    std::sort(out.wanted.begin(), out.wanted.end(), before);
    std::sort(out.draw.begin(), out.draw.end(), [&](const DrawPatch& a, const DrawPatch& b) { return before(a.key, b.key); });
  }

  LodSelection out;

 private:
  const TerrainParams& terrain_;
  const LodParams& lod_;
  const LodQuery& q_;
};

}  // namespace

LodSelection selectLod(const TerrainParams& terrain, const LodParams& lod, const LodQuery& query) {
  Selector s(terrain, lod, query);
  const int top = lodTopLevel(lod, query.viewMetres);
  const double size = tileSize(terrain, top);
  const TileKey centre = tileAt(terrain, query.eye.x, query.eye.z, top);
  const int r = static_cast<int>(std::ceil(query.viewMetres / size)) + 1;
  for (int dz = -r; dz <= r; ++dz) {
    for (int dx = -r; dx <= r; ++dx) {
      const TileKey root{top, centre.x + dx, centre.z + dz};
      if (lodDistance(terrain, root, query.eye, query.eyeHeight) <= query.viewMetres) s.visit(root, true);
    }
  }
  s.sortCoarseThenNear();
  return s.out;
}

}  // namespace sky
