// The runways' lights (core/terrain/runway_lights.h) as glowing points, relative to the camera
// (their offsets computed in double on the CPU). A near light is a glow 2.5 m across; a far one
// stays three pixels wide and dims as its light spreads over more of the view than it fills, and
// as the air between takes it, so a runway still shows 20 km out on a clear night.
layout(location = 0) in vec3 aRelative;  // metres from the camera
layout(location = 1) in vec4 aColour;    // rgb; a: the sequenced flash's phase (below 0: steady)

uniform mat4 uViewProjection;   // projection * rotation-only view
uniform float uLogDepth;        // 2 / log2(far + 1), as lit_surface.glsl's
uniform float uPixelsPerRadian; // the viewport's height over its vertical field of view
uniform float uBrightness;      // 0 by day, 1 once it is dark
uniform float uTime;            // seconds, wrapped (the flash)

out vec3 vColour;

void main() {
  float d = max(length(aRelative), 1.0);
  // Drawn a thousandth of the way nearer: a coarse far patch's surface may rise a little above
  // the runway's level between its vertices.
  gl_Position = uViewProjection * vec4(aRelative * (1.0 - 0.001), 1.0);
  gl_Position.z = (log2(1.0 + gl_Position.w) * uLogDepth - 1.0) * gl_Position.w;  // as tree.vert's
  float glow = 2.5 * uPixelsPerRadian / d;  // pixels
  float light = 1.6 * uBrightness * pow(clamp(glow / 3.0, 0.0, 1.0), 0.3) * exp(-d / 35000.0);
  if (aColour.a >= 0.0) {
    // The flash: a twentieth of each half second, bar after bar towards the threshold.
    bool lit = fract(uTime * 2.0 - aColour.a) < 0.05;
    light *= lit ? 2.5 : 0.0;
    glow *= 1.5;
  }
  gl_PointSize = clamp(glow, 3.0, 16.0);
  vColour = aColour.rgb * light;
}
