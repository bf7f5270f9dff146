// The procedural plane: size and orientation in body axes, unit normals that agree with the
// winding, and closed parts whose faces all point outwards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/flight/aircraft_mesh.h"

namespace sky {
namespace {

glm::vec3 position(const AircraftVertex& v) { return {v.px, v.py, v.pz}; }
glm::vec3 normal(const AircraftVertex& v) { return {v.nx, v.ny, v.nz}; }

TEST(AircraftMesh, LowPolyTriangleList) {
  const std::vector<AircraftVertex> mesh = buildAircraftMesh();
  ASSERT_EQ(mesh.size() % 3, 0u);
  const std::size_t triangles = mesh.size() / 3;
  EXPECT_GE(triangles, 100u);
  EXPECT_LE(triangles, 400u);
}

TEST(AircraftMesh, TenMetresLongAndWideInBodyAxes) {
  const std::vector<AircraftVertex> mesh = buildAircraftMesh();
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const AircraftVertex& v : mesh) {
    lo = glm::min(lo, position(v));
    hi = glm::max(hi, position(v));
  }
  EXPECT_NEAR(hi.x - lo.x, 10.0f, 1.0f);  // length along +X (nose)
  EXPECT_NEAR(hi.z - lo.z, 10.0f, 1.0f);  // span along Z (wings)
  EXPECT_LT(hi.y - lo.y, 4.0f);           // low and flat
  EXPECT_GT(hi.y, 1.5f);                  // the fin stands up (+Y is the top)
  EXPECT_NEAR(hi.z, -lo.z, 1e-5f);        // symmetric wings
  EXPECT_GT(hi.x, 4.5f);                  // the nose points along +X
}

TEST(AircraftMesh, FlatUnitNormalsAgreeWithCounterClockwiseWinding) {
  const std::vector<AircraftVertex> mesh = buildAircraftMesh();
  for (std::size_t i = 0; i < mesh.size(); i += 3) {
    const glm::vec3 a = position(mesh[i]), b = position(mesh[i + 1]), c = position(mesh[i + 2]);
    const glm::vec3 face = glm::cross(b - a, c - a);
    ASSERT_GT(glm::length(face), 1e-6f) << "degenerate triangle " << i / 3;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 n = normal(mesh[i + k]);
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
      EXPECT_GT(glm::dot(n, glm::normalize(face)), 0.9999f) << "triangle " << i / 3;
    }
  }
}

// Every edge is shared by exactly two triangles that run along it in opposite directions
// (closed, consistently wound parts), and each connected part encloses positive volume, so
// its counter-clockwise faces look outwards.
TEST(AircraftMesh, ClosedPartsWithOutwardFaces) {
  const std::vector<AircraftVertex> mesh = buildAircraftMesh();
  using Key = std::tuple<float, float, float>;
  const auto key = [](const glm::vec3& p) { return Key{p.x, p.y, p.z}; };
  const std::size_t triangles = mesh.size() / 3;
  std::map<std::pair<Key, Key>, std::vector<std::size_t>> directed;  // edge a->b: triangles
  for (std::size_t t = 0; t < triangles; ++t) {
    for (int k = 0; k < 3; ++k) {
      const Key a = key(position(mesh[3 * t + k])), b = key(position(mesh[3 * t + (k + 1) % 3]));
      directed[{a, b}].push_back(t);
    }
  }
  std::vector<std::size_t> part(triangles);
  std::iota(part.begin(), part.end(), 0);
  const auto find = [&](std::size_t t) {
    while (part[t] != t) t = part[t] = part[part[t]];
    return t;
  };
  for (const auto& [edge, users] : directed) {
    ASSERT_EQ(users.size(), 1u) << "an edge is used twice in one direction";
    const auto twin = directed.find({edge.second, edge.first});
    ASSERT_NE(twin, directed.end()) << "an open edge";
    part[find(users[0])] = find(twin->second[0]);
  }
  std::map<std::size_t, double> volume;  // signed, by the divergence theorem
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::dvec3 a(position(mesh[3 * t])), b(position(mesh[3 * t + 1])), c(position(mesh[3 * t + 2]));
    volume[find(t)] += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  EXPECT_GE(volume.size(), 5u);  // fuselage, canopy, two wings, two tailplanes, fin
  for (const auto& [root, v] : volume) EXPECT_GT(v, 0.0) << "a part is inside out";
}

}  // namespace
}  // namespace sky
