// Terrain tiles, drawn relative to the camera. The model transform of a tile is a pure
// translation (uTileOffset), so its normal matrix is the identity and normals pass through.
layout(location = 0) in vec3 aPosition;  // metres from the tile origin
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;
layout(location = 3) in float aCoarseHeight;  // the next coarser level's height here

uniform mat4 uViewProjection;  // projection * rotation-only view (camera at the origin)
uniform vec3 uTileOffset;      // tile origin minus camera position, computed in double
// Level-of-detail morph (core/terrain/lod_selection.h): towards the coarse height from
// uMorph.x to uMorph.y metres, distance measured as sqrt(dx^2 + dz^2 + uEyeHeight^2).
uniform vec2 uMorph;
uniform float uEyeHeight;  // the camera's height above the ground under it, metres

out vec3 vRelative;  // fragment position relative to the camera (lighting, fog)
out vec3 vNormal;
out vec3 vColour;
out float vHeight;  // metres above sea level, negative under water (before flattening)
out float vLogZ;        // 1 + clip w, for the logarithmic depth (lit_surface.glsl)

void main() {
  vec3 p = aPosition;
  vec2 across = p.xz + uTileOffset.xz;  // camera-relative, horizontal
  float d = sqrt(dot(across, across) + uEyeHeight * uEyeHeight);
  float k = clamp((d - uMorph.x) / (uMorph.y - uMorph.x), 0.0, 1.0);
  p.y = mix(p.y, aCoarseHeight, k);
  vHeight = p.y;
  p.y = max(p.y, 0.0);  // the sea is a flat surface at y = 0 over the drowned terrain
  vRelative = p + uTileOffset;
  vNormal = aNormal;
  vColour = aColour.rgb;
  gl_Position = uViewProjection * vec4(vRelative, 1.0);
  vLogZ = 1.0 + gl_Position.w;
}
