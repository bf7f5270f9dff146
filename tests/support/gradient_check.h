// For the tests: how far a terrain's analytic gradient is from the difference quotient of its
// heights, along a line of points 380 km long across coasts, plains and ranges.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/terrain/terrain.h"

namespace sky {

struct GradientCheck {
  double worst = 0.0;  // the largest difference in either axis
  int steep = 0;       // points steeper than 0.5, where the continents' damping acts
};

// `points` points, central differences `e` metres either side.
inline GradientCheck checkGradient(const Terrain& terrain, int points, double e = 1e-3) {
  GradientCheck c;
  for (int i = 0; i < points; ++i) {
    const double x = -300000.0 + i * 211.37, z = 200000.0 - i * 157.93;
    const NoiseSample s = terrain.sample(x, z);
    const double gx = (terrain.heightAt(x + e, z) - terrain.heightAt(x - e, z)) / (2 * e);
    const double gz = (terrain.heightAt(x, z + e) - terrain.heightAt(x, z - e)) / (2 * e);
    c.worst = std::max({c.worst, std::fabs(gx - s.ddx), std::fabs(gz - s.ddz)});
    c.steep += std::hypot(s.ddx, s.ddz) > 0.5;
  }
  return c;
}

}  // namespace sky
