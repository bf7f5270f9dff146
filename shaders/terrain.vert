// Terrain patches, instanced: every patch is the same grid of (cells + 1)^2 vertices, its
// heights, normals, colours and moisture fetched from its layer of a texture-array page
// (core/terrain/tile_texels.h), drawn relative to the camera. The model transform of a patch
// is a translation and a scale in x and z only, so normals pass through.
layout(location = 0) in vec2 aGrid;   // vertex column and row in the patch
layout(location = 1) in vec4 aPatch;  // origin minus camera x, z (computed in double); cell metres; layer
// Level-of-detail morph (core/terrain/lod_selection.h): towards the next coarser level from
// aMorph.x to aMorph.y metres, distance measured as sqrt(dx^2 + dz^2 + uEyeHeight^2); then
// the origin's place in the waves' period (metres).
layout(location = 2) in vec4 aMorph;

uniform highp usampler2DArray uTiles;
uniform mat4 uViewProjection;  // projection * rotation-only view (camera at the origin)
uniform float uEyeHeight;      // the camera's height above the ground under it, metres
uniform float uCameraY;        // the camera's height above sea level, metres

out vec3 vRelative;  // fragment position relative to the camera (lighting, fog)
out vec3 vNormal;
out vec3 vColour;   // the land under the beach (terrain.frag draws the beach)
out float vMoisture;  // 0..1 (continents)
out float vHeight;  // metres above sea level, negative under water (before flattening)
out vec2 vWave;     // metres within the waves' period, running on across patches
out float vLogZ;    // 1 + clip w, for the logarithmic depth (lit_surface.glsl)

struct Texel {
  float height;
  vec3 normal;
  vec3 colour;
  float moisture;
  float coarseHeight;
  vec3 coarseNormal;  // the next coarser level's normal here
};

const float kLowestHeight = -16384.0, kHeightStep = 1.0 / 512.0;  // tile_texels.h

float fromSnorm16(uint bits) {
  int s = int(bits << 16) >> 16;  // sign-extend the low 16 bits
  return max(float(s) / 32767.0, -1.0);
}

float fromSnorm8(uint bits) {
  int s = int(bits << 24) >> 24;  // sign-extend the low 8 bits
  return max(float(s) / 127.0, -1.0);
}

float fromHeight24(uint bits) { return float(bits & 0xffffffu) * kHeightStep + kLowestHeight; }

vec3 upNormal(float nx, float nz) { return vec3(nx, sqrt(max(1.0 - nx * nx - nz * nz, 0.0)), nz); }

Texel fetchTexel(ivec2 at, int layer) {
  uvec4 t = texelFetch(uTiles, ivec3(at, layer), 0);
  Texel o;
  o.height = fromHeight24(t.x);
  o.normal = upNormal(fromSnorm16(t.y), fromSnorm16(t.y >> 16));
  o.colour = vec3(float(t.z & 255u), float((t.z >> 8) & 255u), float((t.z >> 16) & 255u)) / 255.0;
  o.moisture = float(t.z >> 24) / 255.0;
  o.coarseHeight = fromHeight24(t.w);
  o.coarseNormal = upNormal(fromSnorm8(t.x >> 24), fromSnorm8(t.w >> 24));
  return o;
}

void main() {
  ivec2 at = ivec2(aGrid);
  int layer = int(aPatch.w);
  Texel t = fetchTexel(at, layer);
  vec2 local = aGrid * aPatch.z;
  vec2 across = local + aPatch.xy;  // camera-relative, horizontal
  float d = sqrt(dot(across, across) + uEyeHeight * uEyeHeight);
  float k = clamp((d - aMorph.x) / (aMorph.y - aMorph.x), 0.0, 1.0);

  // The coarse height was built on the CPU (the tests check it); normal, colour and moisture
  // morph too, towards what the coarser level draws here: its own normal where it has a vertex,
  // else the mean of the two vertices the coarse grid's edge through this one joins (terrain.h,
  // coarseHeightAt), so lighting does not jump when a patch changes level.
  vec3 normal = t.normal, colour = t.colour;
  float moisture = t.moisture;
  ivec2 odd = at & 1;
  if (k > 0.0) {
    vec3 coarseNormal = t.coarseNormal, coarseColour = colour;
    float coarseMoisture = moisture;
    if ((odd.x | odd.y) != 0) {
      ivec2 along = odd.x != 0 && odd.y != 0 ? ivec2(1, -1) : odd;
      Texel a = fetchTexel(at - along, layer), b = fetchTexel(at + along, layer);
      coarseNormal = 0.5 * (a.coarseNormal + b.coarseNormal);
      coarseColour = 0.5 * (a.colour + b.colour);
      coarseMoisture = 0.5 * (a.moisture + b.moisture);
    }
    normal = normalize(mix(normal, coarseNormal, k));
    colour = mix(colour, coarseColour, k);
    moisture = mix(moisture, coarseMoisture, k);
  }
  float height = mix(t.height, t.coarseHeight, k);

  vHeight = height;
  vRelative = vec3(across.x, max(height, 0.0) - uCameraY, across.y);  // the sea: flat at y = 0 over drowned land
  vNormal = normal;
  vColour = colour;
  vMoisture = moisture;
  vWave = aMorph.zw + local;
  gl_Position = uViewProjection * vec4(vRelative, 1.0);
  vLogZ = 1.0 + gl_Position.w;
}
