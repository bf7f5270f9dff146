#include "core/flight/flight_instruments.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include "core/math/units.h"

namespace sky {

namespace {


// A direction at `elevation` above the horizon and `azimuth` from +x towards +z (radians).
glm::dvec3 directionAt(double elevation, double azimuth) {
  return {std::cos(elevation) * std::cos(azimuth), std::sin(elevation), std::cos(elevation) * std::sin(azimuth)};
}

}  // namespace

double verticalSpeedAngle(double metresPerSecond) {
  return (-90.0 + 170.0 * std::clamp(metresPerSecond / 10.0, -1.0, 1.0)) * kRadiansPerDegree;
}

double compassHeading(double headingDeg) { return std::fmod(std::fmod(headingDeg + 90.0, 360.0) + 360.0, 360.0); }

PanelDials panelDials(double speed, double altitude, double verticalSpeed, double headingDeg, double pitchDeg, double rollDeg) {
  constexpr double kTurn = 2.0 * kPi;
  PanelDials d;
  d.airspeed = std::clamp(speed / kPanelTopSpeed, 0.0, 1.0) * (300.0 * kRadiansPerDegree);
  const double metres = std::max(altitude, 0.0);
  d.altitudeHundreds = std::fmod(metres / 1000.0, 1.0) * kTurn;
  d.altitudeThousands = std::fmod(metres / 10000.0, 1.0) * kTurn;
  d.verticalSpeed = verticalSpeedAngle(verticalSpeed);
  d.compassDegrees = compassHeading(headingDeg);
  d.horizonRoll = rollDeg * kRadiansPerDegree;
  d.horizonDrop = std::clamp(pitchDeg / 40.0, -0.9, 0.9);  // 40 degrees of pitch to the rim
  return d;
}

std::optional<glm::dvec2> projectDirection(const Camera& camera, const glm::dvec3& direction) {
  const double z = glm::dot(direction, camera.front);
  if (!(z > 1e-3 * glm::length(direction))) return std::nullopt;
  const double tanHalf = std::tan(0.5 * static_cast<double>(camera.fovY));
  const double x = glm::dot(direction, camera.right) / z / (tanHalf * camera.aspect);
  const double y = glm::dot(direction, camera.up) / z / tanHalf;
  return glm::dvec2(0.5 + 0.5 * x, 0.5 - 0.5 * y);
}

CockpitInstruments cockpitInstruments(const Camera& camera, const glm::dvec3& velocity) {
  CockpitInstruments out;
  const double heading = std::atan2(camera.front.z, camera.front.x);
  for (int degrees = 0; degrees <= 80; degrees += 10) {
    for (const int sign : {1, -1}) {
      if (degrees == 0 && sign < 0) continue;
      const double elevation = sign * degrees * kRadiansPerDegree;
      const double half = (degrees == 0 ? 60.0 : 5.0) * kRadiansPerDegree;
      const auto a = projectDirection(camera, directionAt(elevation, heading - half));
      const auto b = projectDirection(camera, directionAt(elevation, heading + half));
      if (a && b) out.ladder.push_back({*a, *b, sign * degrees});
    }
  }
  if (glm::length(velocity) > 1e-6) out.flightPath = projectDirection(camera, velocity);
  return out;
}

}  // namespace sky
