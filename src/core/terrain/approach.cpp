#include "core/terrain/approach.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/math/units.h"

namespace sky {
namespace {

// Compass degrees (0 north = -z, 90 east = +x) of a direction in the (x, z) plane, 0..360.
double compass(const glm::dvec2& d) { return std::fmod(std::atan2(d.x, -d.y) * kDegreesPerRadian + 360.0, 360.0); }

double wrapDegrees(double a) { return std::remainder(a, 360.0); }

}  // namespace

Approach approachTo(const Airfield& field, const glm::dvec3& position, double headingDegrees) {
  const glm::dvec2 plane(position.x, position.z);
  const double heading = headingDegrees / kDegreesPerRadian;
  const glm::dvec2 facing(std::sin(heading), -std::cos(heading));
  // Land along the direction nearer the heading; `along` points to the lower number's heading.
  const glm::dvec2 land = glm::dot(facing, field.along) >= 0.0 ? field.along : -field.along;
  const glm::dvec2 right(-land.y, land.x);  // a quarter turn clockwise, seen from above
  const glm::dvec2 threshold = field.centre - land * (0.5 * field.length);

  Approach a;
  const int tens = static_cast<int>(std::lround(compass(land) / 10.0)) % 36;
  a.runwayNumber = tens == 0 ? 36 : tens;
  const glm::dvec2 from = plane - threshold;
  a.distance = glm::length(from);
  a.toThreshold = -glm::dot(from, land);
  a.offCentreline = glm::dot(from, right);
  const double height = position.y - field.elevation;
  a.aboveGlidePath = height - std::max(a.toThreshold, 0.0) * std::tan(kGlidePathDegrees / kDegreesPerRadian);
  // Aim at the centre line half the way in (at the threshold once over it or past it): a track
  // that closes on the line and flattens out along it.
  const glm::dvec2 aim = threshold - land * (0.5 * std::max(a.toThreshold, 0.0));
  const glm::dvec2 toAim = aim - plane;
  const double track = glm::length(toAim) > 1.0 ? compass(toAim) : compass(land);
  a.turnDegrees = wrapDegrees(track - headingDegrees);
  return a;
}

}  // namespace sky
