// Shared by every lit, fogged surface (terrain.frag, aircraft.frag), prepended to them after
// the #version line: Phong lighting, distance fog towards the sky behind the fragment, and
// logarithmic depth.
uniform vec3 uSunDirection;  // unit, towards the sun
uniform vec3 uSunColour;
uniform vec3 uAmbient;
uniform samplerCube uSky;  // fog colour: the sky behind the fragment (render/lighting.h)
uniform float uFogStart;
uniform float uFogEnd;
uniform float uLogDepth;  // 2 / log2(far + 1)

// Ambient + Lambert diffuse + specular (no highlight on faces turned from the sun).
// `relative`: the fragment's position relative to the camera.
vec3 phong(vec3 albedo, vec3 n, vec3 relative, float shininess, float specularStrength) {
  vec3 l = normalize(uSunDirection);
  vec3 v = normalize(-relative);
  float diffuse = max(dot(n, l), 0.0);
  vec3 r = reflect(-l, n);
  float specular = specularStrength * pow(max(dot(v, r), 0.0), shininess) * step(0.0, dot(n, l));
  return albedo * (uAmbient + diffuse * uSunColour) + specular * uSunColour;
}

// Linear fog from uFogStart to uFogEnd, towards the sky seen through the fragment.
vec4 fogged(vec3 lit, vec3 relative) {
  float fog = clamp((uFogEnd - length(relative)) / (uFogEnd - uFogStart), 0.0, 1.0);
  return vec4(mix(texture(uSky, relative).rgb, lit, fog), 1.0);
}

// Logarithmic depth (core/math/depth.h) from 1 + clip w: exact enough from 1 m to the far
// plane at any altitude. WebGL2 has no glClipControl, so reversed-Z with a float depth buffer
// is not portable; writing the depth costs early-z, which this scene can afford.
float logDepth(float logZ) { return log2(logZ) * uLogDepth * 0.5; }
