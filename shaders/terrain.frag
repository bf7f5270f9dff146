// The terrain: land in its vertices' colours under a beach drawn per fragment, with close-up
// detail (continents), and shiny rippled water at sea level; lit and fogged by lit_surface.glsl,
// its noise from surface_noise.glsl.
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
uniform bool uDetail;        // close-up detail on the ground (continents, --detail on)
// The nearest airfields' runways (core/terrain/airfields.h; TerrainRenderer::kRunways of them).
uniform int uRunways;         // how many of the entries below are in use
uniform vec4 uRunway[4];      // xy: the runway's centre from the camera (x, z), metres; zw: the unit (x, z) along it
uniform vec2 uRunwaySize[4];  // half its length and half its width, metres

out vec4 fragColour;

const float kDetailFar = 1500.0;  // metres: the detail fades out from half of this to this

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

// How much of a pixel `aa` metres across, centred at x, lies in [lo, hi] (a box filter in one axis).
float band(float x, float lo, float hi, float aa) {
  return clamp((min(x + 0.5 * aa, hi) - max(x - 0.5 * aa, lo)) / aa, 0.0, 1.0);
}

// The runway under a fragment (`rel`: its (x, z) from the camera, `relDx` and `relDy` its change
// to the next pixel): how much of it is asphalt (x) and how much white paint (y): the edge lines,
// the centre line's dashes, at each end the threshold's stripes and, further in, the aiming
// point's bars, each filtered over the metres a pixel covers along and across the runway.
vec2 runwayCover(vec2 rel, vec2 relDx, vec2 relDy) {
  for (int i = 0; i < 4; ++i) {
    if (i >= uRunways) break;
    vec2 d = rel - uRunway[i].xy, along = uRunway[i].zw, side = vec2(-along.y, along.x);
    float u = dot(d, along), v = dot(d, side);
    float aaU = max(abs(dot(relDx, along)) + abs(dot(relDy, along)), 0.01);
    float aaV = max(abs(dot(relDx, side)) + abs(dot(relDy, side)), 0.01);
    float halfLength = uRunwaySize[i].x, halfWidth = uRunwaySize[i].y;
    float asphalt = band(u, -halfLength, halfLength, aaU) * band(v, -halfWidth, halfWidth, aaV);
    if (asphalt <= 0.0) continue;
    float across = abs(v), fromEnd = halfLength - abs(u);  // metres from the nearer threshold
    float paint = band(across, halfWidth - 1.8, halfWidth - 0.9, aaV);
    paint = max(paint, band(across, 0.0, 0.45, aaV) * band(mod(u, 50.0), 0.0, 30.0, aaU) * band(fromEnd, 60.0, 1e5, aaU));
    float stripes = band(mod(across - 1.5, 3.6), 0.0, 1.8, aaV) * band(across, 1.5, halfWidth - 3.0, aaV);
    paint = max(paint, band(fromEnd, 6.0, 36.0, aaU) * stripes);
    float aim = halfLength >= 500.0 ? 300.0 : 150.0;
    paint = max(paint, band(fromEnd, aim, aim + 45.0, aaU) * band(across, 0.27 * halfWidth, 0.65 * halfWidth, aaV));
    return vec2(asphalt, asphalt * paint);
  }
  return vec2(0.0);
}

// Five octaves of noise over the ground, cells from 8 m down to 0.3 m, each faded out as its
// cells near two pixels (`footprint`: metres a pixel covers) and all by `fade`: the first two
// octaves' value (coarse), the other three's (fine), and the slope of a bump field whose height
// is in proportion to each octave's cell size (per metre, world x and z); and the 3.6 m, 1.6 m and
// 0.7 m octaves alone, for the shapes cut out of them.
struct Detail {
  float coarse, fine;
  vec2 slope;
  float shrub, shrubWeight;  // the 3.6 m octave alone, and how much of it is left
  float clump, clumpWeight;  // the 1.6 m octave alone, likewise
  float grain, grainWeight;  // the 0.7 m octave alone, likewise
};

Detail groundDetail(vec2 wave, float footprint, float fade) {
  const uint cells = 512u;
  Detail d = Detail(0.0, 0.0, vec2(0.0), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  vec2 p = wave * (float(cells) / uWavePeriod), axis = vec2(1.0, 0.0);
  float cell = uWavePeriod / float(cells);
  for (int k = 0; k < 5; ++k) {
    float w = fade * octaveFade(cell, footprint);
    if (w <= 0.0) break;  // finer octaves fade sooner
    vec3 n = gradientNoise(p, cells, uint(k) + 1u);
    if (k < 2) d.coarse += w * n.x * (k == 0 ? 0.65 : 0.35);
    else d.fine += w * n.x * 0.4;
    if (k == 1) {
      d.shrub = n.x;
      d.shrubWeight = w;
    } else if (k == 2) {
      d.clump = n.x;
      d.clumpWeight = w;
    } else if (k == 3) {
      d.grain = n.x;
      d.grainWeight = w;
    }
    d.slope += w * fromOctave(n.yz, axis);
    p = nextOctave(mod(p, float(cells)));
    axis = nextOctave(axis) * 0.4472136;
    cell *= 0.4472136;  // 1 / sqrt(5)
  }
  return d;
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
    vec3 n = gradientNoise(p + 1.5 * vec2(cos(a), sin(a)), cells, 101u + uint(k));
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
  vec2 relativeDx = dFdx(vRelative.xz), relativeDy = dFdy(vRelative.xz);  // metres to the next pixel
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
    vec2 runway = runwayCover(vRelative.xz, relativeDx, relativeDy);
    if (uDetail) {
      // What the ground is decides its detail: plants mottle, rock shows strata and is rough,
      // sand has a fine grain, snow barely any.
      float fade = 1.0 - smoothstep(0.5 * kDetailFar, kDetailFar, length(vRelative));
      Detail d = groundDetail(vWave, footprint, fade);
      float snow = smoothstep(0.7, 0.85, min(min(vColour.r, vColour.g), vColour.b)) * (1.0 - sandy);
      float rock = max(smoothstep(0.15, 0.3, steepness), smoothstep(1900.0, 2400.0, vHeight)) * (1.0 - sandy) * (1.0 - snow);
      float plants = (1.0 - rock) * (1.0 - sandy) * (1.0 - snow);
      // Strata: layers 1.7 m thick along the height, bent by the coarse noise.
      float strata = fade * octaveFade(1.7, heightFootprint) * sin(vHeight * (6.2831853 / 1.7) + 4.0 * d.coarse);
      float variation = plants * (0.5 * d.coarse + 0.3 * d.fine) + rock * (0.15 * d.coarse + 0.2 * strata + 0.35 * d.fine) +
                        sandy * 0.25 * d.fine + snow * 0.06 * d.fine;
      albedo *= 1.0 + variation;
      albedo.r *= 1.0 + 0.25 * plants * d.coarse;  // drier-looking patches among the plants
      // Crisp structure at the scale of metres: the 1.6 m and 0.7 m octaves cut at a level, their
      // edge about a pixel wide (the noise changes by about 1.4 a cell), so tufts and stones stay
      // sharp up close and fade into the mottling as their cells shrink towards two pixels.
      float clumpEdge = max(0.9 * footprint / 1.6, 0.04), grainEdge = max(0.9 * footprint / 0.72, 0.04);
      // Shrubs stand in clumps of a few metres among the grass (more where the land is wet),
      // darker and with a crisp edge.
      float shrubEdge = max(0.9 * footprint / 3.6, 0.04);
      float shrub = smoothstep(0.3 - 0.45 * vMoisture - shrubEdge, 0.3 - 0.45 * vMoisture + shrubEdge, d.shrub);
      albedo = mix(albedo, albedo * vec3(0.62, 0.74, 0.58), plants * d.shrubWeight * shrub);
      // Plants grow in tufts with bare soil between them, more of it where the land is dry.
      float bare = 1.0 - smoothstep(-clumpEdge, clumpEdge, d.clump + 0.55 * vMoisture - 0.05);
      float tips = smoothstep(0.25 - grainEdge, 0.25 + grainEdge, d.grain);
      vec3 soil = vec3(0.30, 0.24, 0.16) * (1.0 + 0.3 * d.coarse);
      albedo = mix(albedo, soil, plants * d.clumpWeight * bare * 0.85);
      albedo *= 1.0 + plants * d.grainWeight * (0.22 * tips - 0.12 * (1.0 - tips)) * (1.0 - bare);
      // Rock breaks into stones: pale faces where the clumps rise, dark cracks where the grain
      // crosses zero.
      float stones = smoothstep(0.3 - clumpEdge, 0.3 + clumpEdge, d.clump);
      float crack = 1.0 - smoothstep(0.5 * grainEdge, 0.08 + grainEdge, abs(d.grain));
      albedo *= 1.0 + rock * (0.18 * d.clumpWeight * stones - 0.4 * d.grainWeight * crack);
      float bump = (0.12 * plants + 0.35 * rock + 0.06 * sandy + 0.05 * snow) * (1.0 - runway.x);
      n = normalize(n - bump * vec3(d.slope.x, 0.0, d.slope.y));
      albedo = mix(albedo, vec3(0.11, 0.11, 0.115) * (1.0 + 0.25 * d.coarse + 0.2 * d.fine), runway.x);
    } else {
      albedo = mix(albedo, vec3(0.11, 0.11, 0.115), runway.x);
    }
    albedo = mix(albedo, vec3(0.78, 0.78, 0.76), runway.y);
    specularStrength = mix(specularStrength, 0.06, runway.x);
    shininess = mix(shininess, 8.0, runway.x);
  }
  fragColour = fogged(phong(albedo, n, vRelative, shininess, specularStrength), vRelative);
  gl_FragDepth = logDepth(vLogZ);
}
