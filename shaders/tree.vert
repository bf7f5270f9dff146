// The forests' near trees, instanced (render/tree_renderer.h): a mesh in the trees' unit space
// (core/terrain/tree_mesh.h: y from foot to top, x and z in crown radii) scaled by each tree's
// height and crown, turned by its yaw and put at its foot, relative to the camera. Also the
// shadow pass's vertex shader (TREE_DEPTH_PASS, tree_depth.glsl: the light keeps its own depth,
// nothing is lit, no sampler is declared).
// A tree is a few metres across, so its light and its air are taken here, per vertex (Gouraud):
// its fragments only look its shadow up and pick between the shaded and the sunlit colour.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;  // sRGB; alpha 1: foliage, 0: bark
layout(location = 3) in vec4 aTree;    // foot minus camera (metres, computed in double), height
// Crown radius, yaw (radians), tint 0..1, and the kind (0 conifer, 1 broadleaf) plus half the
// tree's opacity (the cards': 1 here).
layout(location = 4) in vec4 aShape;

uniform mat4 uViewProjection;  // projection * rotation-only view (camera at the origin)
#ifndef TREE_DEPTH_PASS
uniform vec2 uMeshFade;        // metres from the eye: the meshes dissolve into the cards from x to y

out vec3 vShaded;   // the colour seen where the sun is shadowed, and where it shines
out vec3 vSunlit;
out vec3 vShadow;   // the shadow map's coordinates in the tree's cascade (lit_surface.glsl's shadowCoord)
flat out float vCascade;      // that cascade, -1 for none
flat out float vShadowWeight; // how much its answer counts (the shadows' strength, the last one's edge)
flat out float vFade;         // 0..1: the share of the tree's pixels left to its card
#endif

vec3 turn(vec3 v, float c, float s) { return vec3(c * v.x - s * v.z, v.y, s * v.x + c * v.z); }

void main() {
  float c = cos(aShape.y), s = sin(aShape.y);
  vec3 scale = vec3(aShape.x, aTree.w, aShape.x);
  vec3 relative = aTree.xyz + turn(aPosition * scale, c, s);
  gl_Position = uViewProjection * vec4(relative, 1.0);
#ifndef TREE_DEPTH_PASS
  // The terrain writes its logarithmic depth per fragment, which costs early depth testing: the
  // trees, layer on layer of small triangles, write theirs per vertex instead (exact at the
  // vertices, interpolated within triangles a few metres across), so hidden fragments are never
  // shaded.
  gl_Position.z = (log2(1.0 + gl_Position.w) * uLogDepth - 1.0) * gl_Position.w;

  vec3 n = normalize(turn(aNormal / scale, c, s));
  // The tint: darker and bluer to lighter and yellower foliage; the bark stays.
  vec3 shade = mix(vec3(0.82, 0.86, 0.92), vec3(1.12, 1.1, 0.9), aShape.z);
  vec3 albedo = aColour.rgb * mix(vec3(1.0), shade, aColour.a);
  vec3 l = normalize(uSunDirection);
  float diffuse = max(dot(n, l), 0.0);
  float specular = 0.04 * pow(max(dot(normalize(-relative), reflect(-l, n)), 0.0), 8.0) * step(0.0, dot(n, l));
  Air air = airTo(relative);
  vShaded = seenThrough(albedo * uAmbient, air);
  vSunlit = seenThrough(albedo * (uAmbient + diffuse * uSunColour) + specular * uSunColour, air);

  // One cascade a tree, the first whose sphere holds its crown (no blend into the next: a tree is
  // far smaller than the band the terrain blends over); the last one's answer fades to light.
  float weight;
  int cascade = cascadeHolding(aTree.xyz + vec3(0.0, 0.6 * aTree.w, 0.0), weight);
  vCascade = float(cascade);
  vShadowWeight = weight;
  vShadow = cascade >= 0 ? shadowCoord(cascade, relative, n, 1.0 - clamp(dot(n, l), 0.0, 1.0)) : vec3(0.0);
  vFade = clamp((length(aTree.xyz) - uMeshFade.x) / (uMeshFade.y - uMeshFade.x), 0.0, 1.0);
#endif
}
