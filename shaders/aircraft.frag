// The same Phong lighting and linear fog as the terrain (terrain.frag), for painted metal:
// matte-ish with a moderate highlight.
in vec3 vRelative;
in vec3 vNormal;
in vec3 vColour;
in float vLogZ;

uniform vec3 uSunDirection;  // unit, towards the sun
uniform vec3 uSunColour;
uniform vec3 uAmbient;
uniform samplerCube uSky;  // fog colour: the sky behind the fragment (render/lighting.h)
uniform float uFogStart;
uniform float uFogEnd;
uniform float uLogDepth;  // 2 / log2(far + 1)

out vec4 fragColour;

void main() {
  vec3 n = normalize(vNormal);
  vec3 l = normalize(uSunDirection);
  vec3 v = normalize(-vRelative);
  float diffuse = max(dot(n, l), 0.0);
  vec3 r = reflect(-l, n);
  float specular = 0.35 * pow(max(dot(v, r), 0.0), 24.0) * step(0.0, dot(n, l));
  vec3 lit = vColour * (uAmbient + diffuse * uSunColour) + specular * uSunColour;

  float d = length(vRelative);
  float fog = clamp((uFogEnd - d) / (uFogEnd - uFogStart), 0.0, 1.0);
  fragColour = vec4(mix(texture(uSky, vRelative).rgb, lit, fog), 1.0);
  gl_FragDepth = log2(vLogZ) * uLogDepth * 0.5;  // logarithmic depth, as terrain.frag
}
