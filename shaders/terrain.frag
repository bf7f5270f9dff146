// The terrain: land in its vertices' colours under a beach drawn per fragment, and shiny rippled
// water at sea level; lit and fogged by lit_surface.glsl, its noise from surface_noise.glsl.
in vec3 vRelative;
in vec3 vNormal;
in vec3 vColour;
in float vMoisture;
in float vHeight;
in vec2 vWave;
in float vLogZ;

uniform float uTime;         // seconds, wrapped to the waves' 60 s period
uniform float uWavePeriod;   // metres: vWave's period, which every noise lattice wraps with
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

// The sea's ripples: the slope of four octaves of noise, cells from 16 m down to 1.4 m, each
// drifting round a loop of 1.5 cells once a minute (so the clock's wrap at 60 s does not jump),
// in turn the other way, so the pattern keeps changing; faded out as cells near two pixels.
// Also how much of the coarsest octave is left (0 far out, where the water turns smooth).
vec3 ripples(vec2 wave, float footprint) {
  const uint cells = 256u;
  vec2 p = wave * (float(cells) / uWavePeriod), axis = vec2(1.0, 0.0), slope = vec2(0.0);
  float cell = uWavePeriod / float(cells), turn = uTime * (6.2831853 / 60.0), first = octaveFade(cell, footprint);
  for (int k = 0; k < 4; ++k) {
    float w = octaveFade(cell, footprint);
    if (w <= 0.0) break;
    float a = (k % 2 == 0 ? turn : -turn) + 1.7 * float(k);
    vec3 n = valueNoise(p + 1.5 * vec2(cos(a), sin(a)), cells, 101u + uint(k));
    slope += w * fromOctave(n.yz, axis);
    p = nextOctave(mod(p, float(cells)));
    axis = nextOctave(axis) * 0.4472136;
    cell *= 0.4472136;
  }
  return vec3(0.025 * slope, first);
}

void main() {
  // Pixel footprints, here where every fragment of the quad takes part (derivatives).
  float footprint = max(length(dFdx(vWave)), length(dFdy(vWave)));  // metres across, the longer way
  float heightFootprint = fwidth(vHeight);                            // metres of height
  vec3 n = normalize(vNormal);
  vec3 albedo;
  float shininess = 2.0;  // matte land
  float specularStrength = 0.02;
  // Per fragment, from the interpolated height: the coast runs smoothly across triangles.
  if (vHeight < 0.0) {
    // Gentle ripples perturb the flat normal; as they fade out far away, a broader highlight
    // stands in for their glitter.
    vec3 r = ripples(vWave, footprint);
    n = normalize(vec3(-r.x, 1.0, -r.y));
    albedo = mix(uShallowWater, uDeepWater, clamp(-vHeight / 40.0, 0.0, 1.0));
    shininess = mix(16.0, 64.0, r.z);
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
