#include "core/terrain/tree_mesh.h"

#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/math/units.h"
#include "core/terrain/forest.h"

namespace sky {

namespace {

constexpr float kPiF = static_cast<float>(kPi);  // core/math/units.h

struct Colour {
  std::uint8_t r, g, b, a;
};
constexpr Colour kBark{77, 56, 38, 0};
constexpr Colour kNeedles{22, 48, 24, 255};
constexpr Colour kLeaves{34, 62, 24, 255};

void add(std::vector<TreeVertex>& out, const glm::vec3& p, const glm::vec3& n, Colour c) {
  const glm::vec3 u = glm::normalize(n);
  out.push_back({p.x, p.y, p.z, u.x, u.y, u.z, c.r, c.g, c.b, c.a});
}

// Foliage darker towards the inside and the bottom: light the canopy lets through.
Colour shaded(Colour c, float y) {
  const float k = 0.7f + 0.3f * y;
  return {static_cast<std::uint8_t>(c.r * k), static_cast<std::uint8_t>(c.g * k), static_cast<std::uint8_t>(c.b * k), c.a};
}

// An upright prism of `sides` from y0 to y1 at radius r (the trunk).
void prism(std::vector<TreeVertex>& out, int sides, float r, float y0, float y1) {
  for (int i = 0; i < sides; ++i) {
    const float a0 = 2.0f * kPiF * i / sides, a1 = 2.0f * kPiF * (i + 1) / sides;
    const glm::vec3 d0(std::cos(a0), 0.0f, std::sin(a0)), d1(std::cos(a1), 0.0f, std::sin(a1));
    const glm::vec3 b0 = d0 * r + glm::vec3(0, y0, 0), b1 = d1 * r + glm::vec3(0, y0, 0);
    const glm::vec3 t0 = d0 * r + glm::vec3(0, y1, 0), t1 = d1 * r + glm::vec3(0, y1, 0);
    // Counter-clockwise seen from outside: angle grows from +x towards +z, so go b0, t0, t1.
    add(out, b0, d0, kBark), add(out, t0, d0, kBark), add(out, t1, d1, kBark);
    add(out, b0, d0, kBark), add(out, t1, d1, kBark), add(out, b1, d1, kBark);
  }
}

// A cone of `sides` from its foot (radius r at y0) to its apex at y1 (one vertex, facing up: the
// tip catches the light), and (`base`) the disc under it.
void cone(std::vector<TreeVertex>& out, int sides, float r, float y0, float y1, Colour c, bool base = true) {
  const float rise = y1 - y0;
  const glm::vec3 apex(0.0f, y1, 0.0f), centre(0.0f, y0, 0.0f);
  for (int i = 0; i < sides; ++i) {
    const float a0 = 2.0f * kPiF * i / sides, a1 = 2.0f * kPiF * (i + 1) / sides;
    const glm::vec3 d0(std::cos(a0), 0.0f, std::sin(a0)), d1(std::cos(a1), 0.0f, std::sin(a1));
    const glm::vec3 p0 = d0 * r + centre, p1 = d1 * r + centre;
    const auto side = [&](const glm::vec3& d) { return d * rise + glm::vec3(0.0f, r, 0.0f); };  // outward in (radial, y)
    add(out, p0, side(d0), shaded(c, y0)), add(out, apex, glm::vec3(0, 1, 0), shaded(c, 1.0f)), add(out, p1, side(d1), shaded(c, y0));
    if (!base) continue;
    add(out, p0, glm::vec3(0, -1, 0), shaded(c, 0.0f)), add(out, p1, glm::vec3(0, -1, 0), shaded(c, 0.0f)),
        add(out, centre, glm::vec3(0, -1, 0), shaded(c, 0.0f));
  }
}

// An icosahedron's triangles, subdivided `levels` times, on the unit sphere.
std::vector<std::array<glm::vec3, 3>> sphere(int levels) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  const glm::vec3 v[12] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  std::vector<std::array<glm::vec3, 3>> tris;
  for (const auto& face : f) tris.push_back({glm::normalize(v[face[0]]), glm::normalize(v[face[1]]), glm::normalize(v[face[2]])});
  for (int l = 0; l < levels; ++l) {
    std::vector<std::array<glm::vec3, 3>> finer;
    for (const auto& tri : tris) {
      const glm::vec3 a = glm::normalize(tri[0] + tri[1]), b = glm::normalize(tri[1] + tri[2]), c = glm::normalize(tri[2] + tri[0]);
      finer.push_back({tri[0], a, c});
      finer.push_back({tri[1], b, a});
      finer.push_back({tri[2], c, b});
      finer.push_back({a, b, c});
    }
    tris = std::move(finer);
  }
  return tris;
}

// A lumpy ellipsoid blob: semi-axes (r, half, r) about `centre`, its surface pushed in and out by a
// fixed pattern so the crown is not a ball.
void blob(std::vector<TreeVertex>& out, int levels, const glm::vec3& centre, float r, float half, Colour c) {
  const auto lump = [](const glm::vec3& u) {
    return 1.0f + 0.10f * std::sin(7.0f * u.x + 3.0f * u.y) * std::cos(5.0f * u.z - 2.0f * u.y);
  };
  for (auto tri : sphere(levels)) {
    // Counter-clockwise seen from outside (the face's normal points away from the centre).
    if (glm::dot(glm::cross(tri[1] - tri[0], tri[2] - tri[0]), tri[0] + tri[1] + tri[2]) < 0.0f) std::swap(tri[1], tri[2]);
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 u = tri[k];
      const glm::vec3 p = centre + glm::vec3(u.x * r, u.y * half, u.z * r) * lump(u);
      const glm::vec3 n(u.x / r, u.y / half, u.z / r);  // the ellipsoid's gradient
      add(out, p, n, shaded(c, p.y));
    }
  }
}

}  // namespace

std::vector<TreeVertex> buildTreeMesh(TreeKind kind) {
  std::vector<TreeVertex> out;
  if (kind == TreeKind::Conifer) {
    // Trunk radius in crown radii for a conifer's usual crown (radius about 0.24 of the height).
    prism(out, 6, forest::kTrunkRadius / 0.24f, 0.0f, 0.3f);
    const float foot = forest::kConiferCrownFoot;
    constexpr int kTiers = 4;
    for (int k = 0; k < kTiers; ++k) {
      const float y0 = foot + k * 0.2f, y1 = k + 1 == kTiers ? 1.0f : y0 + 0.36f;
      cone(out, 12, (1.0f - y0) / (1.0f - foot), y0, y1, kNeedles);
    }
    return out;
  }
  prism(out, 6, forest::kTrunkRadius / 0.38f, 0.0f, forest::kBroadleafCrownCentre);
  const float cy = forest::kBroadleafCrownCentre, half = forest::kBroadleafCrownHalf;
  blob(out, 1, glm::vec3(0.0f, cy + 0.02f, 0.0f), 0.86f, half * 0.86f, kLeaves);
  blob(out, 0, glm::vec3(0.42f, cy - 0.06f, 0.18f), 0.5f, half * 0.55f, kLeaves);
  blob(out, 0, glm::vec3(-0.3f, cy + 0.05f, -0.4f), 0.5f, half * 0.55f, kLeaves);
  return out;
}

std::vector<TreeVertex> buildTreeShadowMesh(TreeKind kind) {
  std::vector<TreeVertex> out;
  if (kind == TreeKind::Conifer) {
    prism(out, 3, forest::kTrunkRadius / 0.24f, 0.0f, forest::kConiferCrownFoot);
    cone(out, 6, 1.0f, forest::kConiferCrownFoot, 1.0f, kNeedles, false);
    return out;
  }
  const float cy = forest::kBroadleafCrownCentre, half = forest::kBroadleafCrownHalf;
  prism(out, 3, forest::kTrunkRadius / 0.38f, 0.0f, cy - half);
  blob(out, 0, glm::vec3(0.0f, cy, 0.0f), 0.92f, half * 0.9f, kLeaves);
  return out;
}

IndexedTreeMesh indexTreeMesh(const std::vector<TreeVertex>& triangles) {
  IndexedTreeMesh mesh;
  std::map<std::array<unsigned char, sizeof(TreeVertex)>, std::uint16_t> seen;
  for (const TreeVertex& v : triangles) {
    std::array<unsigned char, sizeof(TreeVertex)> bytes;
    std::memcpy(bytes.data(), &v, sizeof v);
    const auto [it, added] = seen.emplace(bytes, static_cast<std::uint16_t>(mesh.vertices.size()));
    if (added) mesh.vertices.push_back(v);
    mesh.indices.push_back(it->second);
  }
  return mesh;
}

std::vector<TreeVertex> buildTreeCard() {
  std::vector<TreeVertex> out;
  const Colour c{255, 255, 255, 255};
  const glm::vec3 normal(0.0f, 0.0f, 1.0f);
  const glm::vec3 a(-1.0f, 0.0f, 0.0f), b(1.0f, 0.0f, 0.0f), up(0.0f, 1.0f, 0.0f);
  add(out, a, normal, c), add(out, b, normal, c), add(out, b + up, normal, c);
  add(out, a, normal, c), add(out, b + up, normal, c), add(out, a + up, normal, c);
  return out;
}

}  // namespace sky
