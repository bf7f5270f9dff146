// Camera math against the textbook formulas (LookAt, perspective), and frustum culling.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/math/camera.h"
#include "core/math/frustum.h"

namespace sky {
namespace {

TEST(Camera, LookAtMatchesFormula3) {
  const glm::dvec3 P(3.0, 4.0, -2.0), T(10.0, 1.0, 5.0), U(0.0, 1.0, 0.0);
  const glm::dmat4 m = lookAtMatrix(P, T, U);
  const glm::dvec3 F = glm::normalize(T - P);
  const glm::dvec3 R = glm::normalize(glm::cross(F, U));
  const glm::dvec3 Uc = glm::cross(R, F);
  // Rotation rows (R, U, -F) times the translation by -P; m[column][row].
  const double rows[3][3] = {{R.x, R.y, R.z}, {Uc.x, Uc.y, Uc.z}, {-F.x, -F.y, -F.z}};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c][r], rows[r][c], 1e-12);
    EXPECT_NEAR(m[3][r], -(rows[r][0] * P.x + rows[r][1] * P.y + rows[r][2] * P.z), 1e-12);
  }
  EXPECT_EQ(m[3][3], 1.0);
  // The same as GLM's.
  const glm::dmat4 g = glm::lookAt(P, T, U);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(m[c][r], g[c][r], 1e-12);
  // The eye maps to the origin, the target onto -z.
  const glm::dvec4 e = m * glm::dvec4(P, 1.0), t = m * glm::dvec4(T, 1.0);
  EXPECT_NEAR(glm::length(glm::dvec3(e)), 0.0, 1e-12);
  EXPECT_NEAR(t.x, 0.0, 1e-12);
  EXPECT_NEAR(t.y, 0.0, 1e-12);
  EXPECT_NEAR(t.z, -glm::length(T - P), 1e-12);
}

TEST(Camera, PerspectiveMatchesFormula4) {
  const float fov = 1.0f, aspect = 1.5f, n = 1.0f, f = 3000.0f;
  const glm::mat4 m = perspectiveMatrix(fov, aspect, n, f);
  const float t = std::tan(fov / 2);
  EXPECT_FLOAT_EQ(m[0][0], 1.0f / (aspect * t));
  EXPECT_FLOAT_EQ(m[1][1], 1.0f / t);
  EXPECT_FLOAT_EQ(m[2][2], -(f + n) / (f - n));
  EXPECT_FLOAT_EQ(m[3][2], -2.0f * f * n / (f - n));
  EXPECT_FLOAT_EQ(m[2][3], -1.0f);
  EXPECT_FLOAT_EQ(m[3][3], 0.0f);
  // Near and far planes map to NDC depth -1 and +1.
  const glm::vec4 pn = m * glm::vec4(0, 0, -n, 1), pf = m * glm::vec4(0, 0, -f, 1);
  EXPECT_NEAR(pn.z / pn.w, -1.0f, 1e-5f);
  EXPECT_NEAR(pf.z / pf.w, 1.0f, 1e-4f);
}

TEST(Camera, LookAlongGivesAnOrthonormalUprightBasis) {
  Camera c;
  c.lookAlong({2.0, 0.6, -1.0}, {0.1, 1.0, 0.0});
  EXPECT_NEAR(glm::length(c.front), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(c.front, glm::normalize(glm::dvec3(2.0, 0.6, -1.0))), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(c.front, c.right), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(c.front, c.up), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(c.right, c.up), 0.0, 1e-12);
  EXPECT_GT(c.up.y, 0.0);
  // Looking straight along the hint still gives a basis.
  c.lookAlong({0.0, 1.0, 0.0}, {0.0, 1.0, 0.0});
  EXPECT_NEAR(glm::length(c.right), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(c.front, c.up), 0.0, 1e-12);
}

TEST(Camera, RelativeRenderingEqualsTheFullTransformFarFromTheOrigin) {
  // A point 50 m in front of a camera 1e8 m out: camera-relative rendering (double offset,
  // float rotation) lands where the exact double transform does.
  Camera c;
  c.position = {1e8, 250.0, -1e8};
  c.lookAlong({0.6, -0.2, 0.77}, {0.0, 1.0, 0.0});
  const glm::dvec3 world = c.position + glm::dvec3(30.0, -5.0, 40.0);
  const glm::dvec4 exact = c.viewMatrix() * glm::dvec4(world, 1.0);
  const glm::vec4 relative = c.rotationViewMatrix() * glm::vec4(c.relative(world), 1.0f);
  EXPECT_NEAR(relative.x, exact.x, 1e-4);
  EXPECT_NEAR(relative.y, exact.y, 1e-4);
  EXPECT_NEAR(relative.z, exact.z, 1e-4);
  // Whereas plain float world coordinates are off by metres out there.
  const glm::vec3 naive = glm::vec3(world) - glm::vec3(c.position);
  EXPECT_GT(glm::length(naive - glm::vec3(30.0f, -5.0f, 40.0f)), 1.0f);
}

TEST(Frustum, CullsBoxesBehindAndKeepsBoxesInFront) {
  Camera c;
  c.lookAlong({1.0, 0.0, 0.0}, {0.0, 1.0, 0.0});
  const Frustum f(c.projectionMatrix() * c.rotationViewMatrix());
  EXPECT_TRUE(f.intersects({100, -10, -10}, {120, 10, 10}));
  EXPECT_FALSE(f.intersects({-120, -10, -10}, {-100, 10, 10}));
  EXPECT_FALSE(f.intersects({c.farPlane + 10.0f, -1, -1}, {c.farPlane + 20.0f, 1, 1}));
  EXPECT_TRUE(f.intersects({-5, -5, -5}, {5, 5, 5}));  // around the camera
}

// Joined with another frustum, a box must be inside both; above() cuts off what is below a
// height. A box swept down along a direction to a floor: behind the camera and high enough, its
// sweep reaches the view; lower, it reaches the floor first.
TEST(Frustum, JoinedCutAndSweepingBoxes) {
  Camera c;
  c.lookAlong({1.0, 0.0, 0.0}, {0.0, 1.0, 0.0});
  const Frustum f(c.projectionMatrix() * c.rotationViewMatrix());
  Camera other = c;
  other.lookAlong({0.0, 0.0, 1.0}, {0.0, 1.0, 0.0});  // looking along +z
  const Frustum both = f & Frustum(other.projectionMatrix() * other.rotationViewMatrix());
  EXPECT_EQ(both.planeCount(), 12);
  EXPECT_TRUE(both.intersects({100, -10, 100}, {120, 10, 120}));  // ahead of both
  EXPECT_FALSE(both.intersects({100, -10, -10}, {120, 10, 10}));  // ahead of one only
  EXPECT_FALSE(f.above(20.0f).intersects({100, -10, -10}, {120, 10, 10}));
  EXPECT_TRUE(f.above(0.0f).intersects({100, -10, -10}, {120, 10, 10}));

  const glm::vec3 light = glm::normalize(glm::vec3(1.0f, -0.1f, 0.0f));  // a low sun behind the camera
  const Frustum casters = f.above(-50.0f).sweepingBoxes(light, -50.0f);
  EXPECT_TRUE(casters.intersects({-520, 80, -20}, {-480, 100, 20})) << "150 m above the floor: it shades 1.5 km on";
  EXPECT_FALSE(casters.intersects({-520, -40, -20}, {-480, -30, 20})) << "20 m above the floor: only 200 m on";
  EXPECT_FALSE(f.intersects({-520, 80, -20}, {-480, 100, 20})) << "the box itself is behind the camera";
}

}  // namespace
}  // namespace sky
