// The terrain: land in its vertices' colours under a beach drawn per fragment, and shiny rippled
// water at sea level; lit and fogged by lit_surface.glsl.
in vec3 vRelative;
in vec3 vNormal;
in vec3 vColour;
in float vMoisture;
in float vHeight;
in vec2 vWave;
in float vLogZ;

uniform float uTime;         // seconds, wrapped to the waves' 60 s period
uniform float uWavePeriod;   // metres: a whole number of them fits into every tile but the finest pairs
uniform vec3 uShallowWater;  // core/terrain/terrain_colour.h
uniform vec3 uDeepWater;
uniform vec3 uSand;
uniform vec3 uWetSand;
uniform bool uContinents;    // the preset (core/terrain/terrain_preset.h): its beach

out vec4 fragColour;

// How much of a fragment is beach (core/terrain/terrain_colour.cpp, terrainBeach and
// continentsBeach: the same formulas), and the sand's colour.
float beach(float h, float steepness, float moisture) {
  if (!uContinents) {
    float cliff = smoothstep(0.25, 0.45, steepness) * smoothstep(2.0, 6.0, h);
    return (1.0 - smoothstep(1.5, 3.0, h)) * (1.0 - cliff);
  }
  float top = 2.0 + 3.0 * (1.0 - moisture);
  return (1.0 - smoothstep(top - 1.0, top + 1.0, h)) * (1.0 - smoothstep(0.1, 0.25, steepness));
}

vec3 sand(float h) {
  return uContinents ? mix(uWetSand, uSand, smoothstep(-1.0, 0.5, h)) : mix(uShallowWater, uSand, smoothstep(-0.5, 0.5, h));
}

void main() {
  float heightFootprint = fwidth(vHeight);  // metres of height a pixel spans (derivatives: before any branch)
  vec3 n = normalize(vNormal);
  vec3 albedo;
  float shininess = 2.0;  // matte land
  float specularStrength = 0.02;
  // Per fragment, from the interpolated height: the coast runs smoothly across triangles.
  if (vHeight < 0.0) {
    // Gentle ripples: travelling waves perturb the flat normal. Positions are within the wave
    // period (small numbers at any distance; terrain.vert), every wave fits a whole number of
    // times into it and into 60 s: the pattern runs on across patches and the clock wraps
    // without a jump.
    vec2 k = vWave * (6.2831853 / uWavePeriod);
    float t = uTime * (6.2831853 / 60.0);
    vec2 ripple = vec2(sin(19.0 * k.x + 16.0 * t) + sin(10.0 * k.x + 16.0 * k.y + 11.0 * t),
                       sin(21.0 * k.y + 12.0 * t) + sin(9.0 * k.y - 13.0 * k.x + 9.0 * t));
    n = normalize(vec3(ripple.x * 0.03, 1.0, ripple.y * 0.03));
    albedo = mix(uShallowWater, uDeepWater, clamp(-vHeight / 40.0, 0.0, 1.0));
    shininess = 64.0;
    specularStrength = 0.9;
  } else {
    // The beach reaches at least a pixel's height further up, so far away, where it is narrower
    // than a pixel, the coast still shows an unbroken line of sand.
    float steepness = 1.0 - n.y, sandy = beach(vHeight - heightFootprint, steepness, vMoisture);
    albedo = mix(vColour, sand(vHeight), sandy);
  }
  fragColour = fogged(phong(albedo, n, vRelative, shininess, specularStrength), vRelative);
  gl_FragDepth = logDepth(vLogZ);
}
