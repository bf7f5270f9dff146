#include <gtest/gtest.h>

#include <cmath>

#include "core/flight/chase_camera.h"

namespace sky {
namespace {

const GroundQuery kFlat = [](double, double) { return 10.0; };

const glm::dvec3 kEast{1.0, 0.0, 0.0};
const glm::dvec3 kSouth{0.0, 0.0, 1.0};  // yaw +90 degrees
const glm::dvec3 kUp{0.0, 1.0, 0.0};

// Runs `seconds` of updates at `fps` with the plane held still.
void hold(ChaseCamera& camera, const glm::dvec3& pos, const glm::dvec3& front, const glm::dvec3& up,
          double seconds, double fps, const GroundQuery& ground = kFlat) {
  const int frames = static_cast<int>(std::round(seconds * fps));
  for (int i = 0; i < frames; ++i) camera.update(pos, front, up, 1.0 / fps, ground);
}

TEST(ChaseCamera, SnapPlacesCameraBehindAndAbove) {
  ChaseCamera camera;
  const glm::dvec3 plane(100.0, 500.0, -40.0);
  camera.snapTo(plane, kEast, kUp, kFlat);
  const glm::dvec3 expected = plane - kEast * 18.0 + kUp * 5.0;  // behind and above
  EXPECT_LT(glm::length(camera.position() - expected), 1e-12);
  EXPECT_LT(glm::length(camera.front() - kEast), 1e-12);
  EXPECT_LT(glm::length(camera.up() - kUp), 1e-12);
}

TEST(ChaseCamera, ConvergesOnStationaryPlane) {
  ChaseCamera camera;
  camera.snapTo({0.0, 300.0, 0.0}, kEast, kUp, kFlat);
  const glm::dvec3 plane(250.0, 400.0, 80.0);  // the plane is suddenly elsewhere
  hold(camera, plane, kSouth, kUp, 4.0, 60.0);
  EXPECT_LT(glm::length(camera.position() - camera.idealPosition(plane, kSouth, kUp)), 0.01);
  EXPECT_LT(glm::length(camera.front() - kSouth), 1e-4);
}

TEST(ChaseCamera, EasingIsFrameRateIndependent) {
  ChaseCamera slow;
  ChaseCamera fast;
  for (ChaseCamera* camera : {&slow, &fast}) camera->snapTo({0.0, 300.0, 0.0}, kEast, kUp, kFlat);
  const glm::dvec3 plane(60.0, 320.0, 0.0);
  hold(slow, plane, kEast, kUp, 0.5, 30.0);
  hold(fast, plane, kEast, kUp, 0.5, 144.0);
  EXPECT_LT(glm::length(slow.position() - fast.position()), 1e-9);
  // And it has not arrived yet: this is lag, not a snap.
  EXPECT_GT(glm::length(slow.position() - slow.idealPosition(plane, kEast, kUp)), 1.0);
}

TEST(ChaseCamera, LagsBehindSuddenTurnThenSettles) {
  ChaseCamera camera;
  const glm::dvec3 plane(0.0, 500.0, 0.0);
  camera.snapTo(plane, kEast, kUp, kFlat);
  camera.update(plane, kSouth, kUp, 1.0 / 60, kFlat);  // plane now faces +Z
  const glm::dvec3 target = camera.idealPosition(plane, kSouth, kUp);
  EXPECT_GT(glm::length(camera.position() - target), 20.0);  // still mostly behind the old nose
  EXPECT_LT(glm::dot(camera.front(), kSouth), 0.5);
  hold(camera, plane, kSouth, kUp, 4.0, 60.0);
  EXPECT_LT(glm::length(camera.position() - target), 0.01);
  EXPECT_GT(glm::dot(camera.front(), kSouth), 1.0 - 1e-6);
}

TEST(ChaseCamera, NeverBelowTerrainOrWater) {
  const GroundQuery plateau = [](double, double) { return 1000.0; };
  const glm::dvec3 steepClimb(0.5, std::sqrt(0.75), 0.0);  // 60 degrees nose up
  const glm::dvec3 climbUp(-std::sqrt(0.75), 0.5, 0.0);
  ChaseCamera camera;
  const glm::dvec3 plane(0.0, 1001.0, 0.0);  // the ideal spot is ~13 m underground
  camera.snapTo(plane, steepClimb, climbUp, plateau);
  EXPECT_GE(camera.position().y, 1002.0);
  for (int i = 0; i < 120; ++i) {
    camera.update(plane, steepClimb, climbUp, 1.0 / 60, plateau);
    ASSERT_GE(camera.position().y, 1002.0);
  }

  const GroundQuery seabed = [](double, double) { return -100.0; };
  camera.snapTo({0.0, 1.0, 0.0}, kEast, kUp, seabed);
  EXPECT_GE(camera.position().y, kSeaLevel + 2.0);
}

TEST(ChaseCamera, BasisStaysOrthonormalThroughALoop) {
  ChaseCamera camera;
  const glm::dvec3 plane(0.0, 500.0, 0.0);
  camera.snapTo(plane, kEast, kUp, kFlat);
  for (int i = 0; i <= 360; ++i) {  // pitch a full loop, one degree per frame
    const double a = glm::radians(static_cast<double>(i));
    const glm::dvec3 front(std::cos(a), std::sin(a), 0.0);
    const glm::dvec3 up(-std::sin(a), std::cos(a), 0.0);
    camera.update(plane, front, up, 1.0 / 60, kFlat);
    ASSERT_NEAR(glm::length(camera.front()), 1.0, 1e-9);
    ASSERT_NEAR(glm::length(camera.up()), 1.0, 1e-9);
    ASSERT_NEAR(glm::dot(camera.front(), camera.up()), 0.0, 1e-9);
  }
}

TEST(ChaseCamera, CockpitViewIsRigid) {
  ChaseCamera camera;
  camera.setViewMode(ViewMode::Cockpit);
  const glm::dvec3 plane(10.0, 400.0, 20.0);
  camera.update(plane, kSouth, kUp, 1.0 / 60, kFlat);
  EXPECT_LT(glm::length(camera.position() - (plane + kUp * 1.0)), 1e-12);
  EXPECT_LT(glm::length(camera.front() - kSouth), 1e-12);

  camera.setViewMode(ViewMode::Chase);  // back out: eases, no jump
  camera.update(plane, kSouth, kUp, 1.0 / 60, kFlat);
  EXPECT_LT(glm::length(camera.position() - plane), 5.0);
}

}  // namespace
}  // namespace sky
