// Depth-buffer mappings, in double: the textbook perspective depth and the logarithmic depth
// that shaders/terrain.frag and shaders/aircraft.frag write (gl_FragDepth). The render layer
// uploads logDepthScale(far) as uLogDepth; the tests use these to compare the two.
//
// Why logarithmic: the perspective depth spends its precision near the camera (window depth
// ~ 1 - near / distance), so with near = 1 m two surfaces 0.5 m apart a few km away share one
// 24-bit value. Reversed-Z with a float depth buffer would fix that, but it needs
// glClipControl, which WebGL2 does not have. log2(1 + w) spreads the precision evenly over
// orders of magnitude on every target, at the cost of early-z for the shaders that write it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sky {

// Window depth in [0, 1] of a point `viewDepth` metres in front of the camera (along its
// axis) under the perspective projection with the given near and far planes.
inline double perspectiveDepth(double viewDepth, double nearPlane, double farPlane) {
  const double ndc = (farPlane + nearPlane) / (farPlane - nearPlane) -
                     2.0 * farPlane * nearPlane / ((farPlane - nearPlane) * viewDepth);
  return ndc * 0.5 + 0.5;
}

// The shaders' uLogDepth: 2 / log2(far + 1).
inline double logDepthScale(double farPlane) { return 2.0 / std::log2(farPlane + 1.0); }

// What the shaders write: log2(1 + w) * uLogDepth * 0.5, w = clip-space w = viewDepth.
// 0 at the eye, 1 at the far plane (where the sky sits, drawn with pos.xyww).
inline double logDepth(double viewDepth, double farPlane) {
  return std::log2(1.0 + viewDepth) * logDepthScale(farPlane) * 0.5;
}

// A window depth as a 24-bit depth buffer stores it.
inline std::uint32_t depthBits24(double depth) {
  return static_cast<std::uint32_t>(std::lround(std::clamp(depth, 0.0, 1.0) * 16777215.0));
}

}  // namespace sky
