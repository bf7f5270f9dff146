// Angles for every file that needs them: pi, and the factors between degrees and radians.
#pragma once

namespace sky {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadiansPerDegree = kPi / 180.0;
inline constexpr double kDegreesPerRadian = 180.0 / kPi;

}  // namespace sky
