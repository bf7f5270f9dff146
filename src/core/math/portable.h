// Elementary functions that give the same bits on every target: written with + - * / and sqrt
// alone (each correctly rounded by IEEE 754, and the build forbids contracting them into fused
// multiply-adds: -ffp-contract=off), never the platform's libm, whose sin, exp or atan2 may
// differ in the last bit between glibc and the WebAssembly build's. The simulation's path
// (core/flight, core/sim) uses these, so a recorded flight replays to the same state bits on the
// desktop and in the page (docs/replays.md).
//
// Accuracy: within a few units in the last place of the libm's results (tests/unit/math); the
// arguments are reduced for |x| up to about 1e6 (radians) and exp's to its finite range.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace sky::portable {

double sin(double x);
double cos(double x);
double exp(double x);
double atan(double x);
double atan2(double y, double x);
double asin(double x);  // x clamped to [-1, 1]

// The rotation by `angle` radians about the unit vector `axis` (glm::angleAxis, portably).
glm::dquat angleAxis(double angle, const glm::dvec3& axis);

}  // namespace sky::portable
