// Shared by every lit, fogged surface (terrain.frag, aircraft.frag, and the trees' shaders, their
// vertex stages too), prepended to them after the #version line: Phong lighting, the sun's
// shadows, the air between the eye and the surface (--air scattering: the aerial perspective;
// --air fog: distance fog towards the sky behind it), and logarithmic depth.
uniform vec3 uSunDirection;  // unit, towards the sun
uniform vec3 uSunColour;
uniform vec3 uAmbient;
uniform samplerCube uSky;  // fog colour: the sky behind the fragment (render/lighting.h)
uniform float uFogStart;
uniform float uFogEnd;
uniform float uLogDepth;  // 2 / log2(far + 1)
// --air scattering (render/lighting.h, core/sky/air_tables.h): the light scattered into the
// segment from the eye (azimuth from the sun x elevation x distance) and its transmittance
// (elevation x distance), radiance per unit sun irradiance; the display mapping's constants.
uniform bool uScattering;
uniform highp sampler3D uAerialInscatter;
uniform highp sampler2D uAerialTransmittance;
uniform float uAerialReach;  // metres: the tables' last slice
uniform float uAirExposure;
uniform float uAirGamma;
// The plane's landing light, after sunset (render/lighting.h): where it is, relative to the
// camera (w: 1 on, 0 off), and where it points (unit).
uniform vec4 uLampPosition;
uniform vec3 uLampDirection;

// The sun's shadows (core/sky/shadow_cascades.h, render/shadow_maps.h): per cascade its light
// clip transform of camera-relative positions, its sphere (centre relative to the camera, radius)
// and its texel's size in metres; one layer of the depth array each, compared in hardware.
uniform highp sampler2DArrayShadow uShadowMap;
uniform int uShadowCascades;  // 0: no shadows
uniform int uShadowTaps;      // 1, or 4 (a softer edge)
uniform float uShadowResolution;
uniform float uShadowStrength;  // 0..1: shadows fade in as the sun rises from the horizon
uniform mat4 uShadowMatrix[4];
uniform vec4 uShadowSphere[4];
uniform vec4 uShadowTexel;

// The lookup is pushed off the surface along its normal by a texel or more (more where the light
// grazes), so a surface never shades itself: cascade i's coordinates (x, y and the depth compared).
vec3 shadowCoord(int i, vec3 relative, vec3 n, float grazing) {
  vec3 at = relative + n * (uShadowTexel[i] * (1.0 + 2.0 * grazing));
  return (uShadowMatrix[i] * vec4(at, 1.0)).xyz * 0.5 + 0.5;
}

// Cascade i's answer: 0 in shadow, 1 in light.
float cascadeLight(int i, vec3 relative, vec3 n, float grazing) {
  vec3 m = shadowCoord(i, relative, n, grazing);
  if (uShadowTaps <= 1) return texture(uShadowMap, vec4(m.xy, float(i), m.z));
  float h = 0.5 / uShadowResolution;  // four 2 x 2 comparisons half a texel apart: a 3 x 3 texel tent
  return 0.25 * (texture(uShadowMap, vec4(m.x - h, m.y - h, float(i), m.z)) +
                 texture(uShadowMap, vec4(m.x + h, m.y - h, float(i), m.z)) +
                 texture(uShadowMap, vec4(m.x - h, m.y + h, float(i), m.z)) +
                 texture(uShadowMap, vec4(m.x + h, m.y + h, float(i), m.z)));
}

bool inSphere(int i, vec3 relative) {
  vec3 d = relative - uShadowSphere[i].xyz;
  return dot(d, d) <= uShadowSphere[i].w * uShadowSphere[i].w;
}

// How much of the sun reaches a fragment: the first cascade whose sphere holds it answers. Over
// the outer sixth of its sphere it blends into the next cascade (where that one holds the
// fragment too), so the change of resolution shows no line; the last one fades to light.
float sunLight(vec3 relative, vec3 n) {
  if (uShadowCascades == 0) return 1.0;
  float grazing = 1.0 - clamp(dot(n, normalize(uSunDirection)), 0.0, 1.0);
  for (int i = 0; i < 4; ++i) {
    if (i >= uShadowCascades) break;
    if (!inSphere(i, relative)) continue;
    float radius = uShadowSphere[i].w;
    float lit = cascadeLight(i, relative, n, grazing);
    float edge = smoothstep(0.83 * radius, radius, length(relative - uShadowSphere[i].xyz));
    if (edge > 0.0) {
      bool last = i + 1 >= uShadowCascades;
      if (last) lit = mix(lit, 1.0, edge);
      else if (inSphere(i + 1, relative)) lit = mix(lit, cascadeLight(i + 1, relative, n, grazing), edge);
    }
    return mix(1.0, lit, uShadowStrength);
  }
  return 1.0;
}

// The first cascade whose sphere holds `p`, -1 for none, and how much its answer counts there:
// the shadows' strength, fading to none over the last cascade's outer sixth. For small things
// (the trees) that take one cascade each, not sunLight's blend.
int cascadeHolding(vec3 p, out float weight) {
  weight = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (i >= uShadowCascades) break;
    if (!inSphere(i, p)) continue;
    float radius = uShadowSphere[i].w;
    float edge = i + 1 >= uShadowCascades ? smoothstep(0.83 * radius, radius, length(p - uShadowSphere[i].xyz)) : 0.0;
    weight = uShadowStrength * (1.0 - edge);
    return i;
  }
  return -1;
}

// The landing light's on a surface: a cone of 14 degrees (full to 8), fading over a few hundred metres.
vec3 landingLight(vec3 n, vec3 relative) {
  if (uLampPosition.w <= 0.0) return vec3(0.0);
  vec3 to = relative - uLampPosition.xyz;
  float metres = max(length(to), 1e-3);
  vec3 l = to / metres;
  float cone = smoothstep(0.970, 0.990, dot(l, uLampDirection));
  float reach = 1.0 / (1.0 + metres * metres / (150.0 * 150.0));
  return vec3(1.0, 0.95, 0.82) * (cone * reach * max(dot(n, -l), 0.0));
}

// Ambient + Lambert diffuse + specular (no highlight on faces turned from the sun), the sun's
// part in its shadows. `relative`: the fragment's position relative to the camera.
vec3 phong(vec3 albedo, vec3 n, vec3 relative, float shininess, float specularStrength) {
  vec3 l = normalize(uSunDirection);
  vec3 v = normalize(-relative);
  float diffuse = max(dot(n, l), 0.0);
  vec3 r = reflect(-l, n);
  float specular = specularStrength * pow(max(dot(v, r), 0.0), shininess) * step(0.0, dot(n, l));
  float sun = diffuse > 0.0 ? sunLight(relative, n) : 1.0;
  return albedo * (uAmbient + sun * diffuse * uSunColour + landingLight(n, relative)) + sun * specular * uSunColour;
}

const float kHalfPi = 1.5707963;
// How bright the lit surfaces are against the physical sky: their colours were made for the fog's
// painted sky, darker than the sky's exposure makes a sunlit field.
const float kLitExposure = 2.0;

struct Air {
  vec3 through;    // the share of the surface's light that comes through (scattering)
  vec3 inscatter;  // the light scattered in on the way, exposed (scattering)
  vec3 sky;        // the sky behind the surface, which it fades into towards the view's end
  float edge;      // 0..1: how far it has faded into that sky
};

// The air between the eye and a point `relative` to it: the aerial perspective (--air
// scattering, looked up as core/sky/air_tables.cpp's tableAerial does, with the same mappings:
// azimuthTexel, aerialElevationTexel, aerialSliceTexel), or (--air fog) linear fog from uFogStart to uFogEnd towards the sky behind it.
// Smooth over a small object, so the trees take it per vertex (tree.vert).
Air airTo(vec3 relative) {
  Air air;
  float metres = length(relative);
  air.sky = texture(uSky, relative).rgb;
  if (!uScattering) {
    air.through = vec3(1.0);
    air.inscatter = vec3(0.0);
    air.edge = 1.0 - clamp((uFogEnd - metres) / (uFogEnd - uFogStart), 0.0, 1.0);
    return air;
  }
  vec3 dir = relative / max(metres, 1e-3);
  vec3 size = vec3(textureSize(uAerialInscatter, 0));
  vec2 sunFlat = length(uSunDirection.xz) > 1e-6 ? normalize(uSunDirection.xz) : vec2(1.0, 0.0);
  float cosAzimuth = length(dir.xz) > 1e-6 ? dot(normalize(dir.xz), sunFlat) : 1.0;
  float azimuth = acos(clamp(cosAzimuth, -1.0, 1.0)) / (2.0 * kHalfPi);
  float elevation = asin(clamp(dir.y, -1.0, 1.0));
  float level = 0.5 + 0.5 * sign(elevation) * sqrt(abs(elevation) / kHalfPi);
  float slice = sqrt(clamp(metres / uAerialReach, 0.0, 1.0)) * size.z - 1.0;
  float near = clamp(slice + 1.0, 0.0, 1.0);  // before the first slice the air fades in from none
  vec3 at = (vec3(azimuth * (size.x - 1.0), level * (size.y - 1.0), max(slice, 0.0)) + 0.5) / size;
  air.inscatter = uAirExposure * texture(uAerialInscatter, at).rgb * near;
  air.through = mix(vec3(1.0), texture(uAerialTransmittance, at.yz).rgb, near);
  air.edge = smoothstep(uFogStart, uFogEnd, metres);
  return air;
}

// A lit colour as seen through `air`. Scattering: the colour is brought into the sky's linear
// space (its power uAirGamma) and taken as a radiance, dimmed by the transmittance, the
// in-scattered light added, and the sum mapped to the display as the sky is (1 - exp(-exposure
// L), power 1 / gamma); so a far surface, all in-scattered light, is the colour of the sky along
// its ray. From half the view to its loaded edge (uFogStart..uFogEnd here) the rest of the way to
// the sky behind it is blended in, so the world's end never shows.
vec3 seenThrough(vec3 lit, Air air) {
  vec3 seen = lit;
  if (uScattering) {
    // The lit colour as a radiance: the display mapping gives a dark colour back about twice as bright.
    vec3 radiance = kLitExposure * pow(clamp(lit, 0.0, 1.0), vec3(uAirGamma));
    seen = pow(1.0 - exp(-(radiance * air.through + air.inscatter)), vec3(1.0 / uAirGamma));
  }
  return mix(seen, air.sky, air.edge);
}

vec4 fogged(vec3 lit, vec3 relative) { return vec4(seenThrough(lit, airTo(relative)), 1.0); }

// Logarithmic depth (core/math/depth.h) from 1 + clip w: exact enough from 1 m to the far
// plane at any altitude. WebGL2 has no glClipControl, so reversed-Z with a float depth buffer
// is not portable; writing the depth costs early-z, which this scene can afford.
float logDepth(float logZ) { return log2(logZ) * uLogDepth * 0.5; }
