// Phong lighting (ambient + Lambert diffuse + specular), shiny water, linear distance fog.
in vec3 vRelative;
in vec3 vNormal;
in vec3 vColour;
in float vWaterDepth;

uniform vec3 uSunDirection;  // unit, towards the sun
uniform vec3 uSunColour;
uniform vec3 uAmbient;
uniform vec3 uFogColour;
uniform float uFogStart;
uniform float uFogEnd;
uniform vec3 uTileOffset;
uniform float uTime;  // seconds, for ripples

out vec4 fragColour;

void main() {
  vec3 n = normalize(vNormal);
  vec3 albedo = vColour;
  float shininess = 2.0;  // matte land
  float specularStrength = 0.02;
  float water = step(0.001, vWaterDepth);
  if (water > 0.5) {
    // Gentle ripples: a few travelling waves perturb the flat normal.
    vec2 w = (vRelative.xz - uTileOffset.xz) * 0.35;  // tile-local: small numbers at any distance
    vec2 ripple = vec2(sin(w.x * 1.3 + uTime * 1.7) + sin(w.x * 0.7 + w.y * 1.1 + uTime * 1.1),
                       sin(w.y * 1.5 + uTime * 1.3) + sin(w.y * 0.6 - w.x * 0.9 + uTime * 0.9));
    n = normalize(vec3(ripple.x * 0.03, 1.0, ripple.y * 0.03));
    albedo = mix(vec3(0.10, 0.36, 0.50), vec3(0.02, 0.10, 0.24), clamp(vWaterDepth / 40.0, 0.0, 1.0));
    shininess = 64.0;
    specularStrength = 0.9;
  }
  vec3 l = normalize(uSunDirection);
  vec3 v = normalize(-vRelative);
  float diffuse = max(dot(n, l), 0.0);
  vec3 r = reflect(-l, n);
  float specular = specularStrength * pow(max(dot(v, r), 0.0), shininess) * step(0.0, dot(n, l));
  vec3 lit = albedo * (uAmbient + diffuse * uSunColour) + specular * uSunColour;

  float d = length(vRelative);
  float fog = clamp((uFogEnd - d) / (uFogEnd - uFogStart), 0.0, 1.0);
  fragColour = vec4(mix(uFogColour, lit, fog), 1.0);
}
