// The forests' trees, instanced (render/tree_renderer.h): a mesh in the trees' unit space
// (core/terrain/tree_mesh.h: y from foot to top, x and z in crown radii) scaled by each tree's
// height and crown, turned by its yaw and put at its foot, relative to the camera; or (uCard)
// the far trees' card, turned to face the eye, whose outline tree.frag cuts.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;  // sRGB; alpha 1: foliage, 0: bark
layout(location = 3) in vec4 aTree;    // foot minus camera (metres, computed in double), height
// Crown radius, yaw (radians), tint 0..1, and the kind (0 conifer, 1 broadleaf) plus half the
// tree's opacity (the far cards thin out: render/tree_renderer.cpp).
layout(location = 4) in vec4 aShape;

uniform mat4 uViewProjection;  // projection * rotation-only view (camera at the origin)
uniform bool uCard;
// 2 / log2(far + 1), as lit_surface.glsl's: the logarithmic depth, here per vertex (0: the shadow
// pass, whose light keeps its own depth).
uniform float uLogDepth;

out vec3 vRelative;  // position relative to the camera (lighting, fog)
out vec3 vNormal;
out vec3 vColour;
out vec2 vCard;      // the cards: across (-1..1) and up (0..1) the card
out vec3 vAcross;    // the cards: the card's horizontal axis and its face's normal, world axes
out vec3 vFace;
out float vKind;
out float vTint;
out float vAlpha;  // 0..1: drawn in that share of its pixels

vec3 turn(vec3 v, float c, float s) { return vec3(c * v.x - s * v.z, v.y, s * v.x + c * v.z); }

void main() {
  float c = cos(aShape.y), s = sin(aShape.y);
  vec3 scale = vec3(aShape.x, aTree.w, aShape.x);
  if (uCard) {
    // Upright, facing the eye: its x across the line of sight, mirrored for half of the trees.
    vec2 toEye = length(aTree.xz) > 1e-3 ? normalize(-aTree.xz) : vec2(0.0, 1.0);
    vFace = vec3(toEye.x, 0.0, toEye.y);
    vAcross = vec3(toEye.y, 0.0, -toEye.x);
    float mirror = s < 0.0 ? -1.0 : 1.0;
    vCard = vec2(aPosition.x * mirror, aPosition.y);
    vRelative = aTree.xyz + vAcross * (aPosition.x * aShape.x) + vec3(0.0, aPosition.y * aTree.w, 0.0);
    vNormal = vFace;
  } else {
    vRelative = aTree.xyz + turn(aPosition * scale, c, s);
    vNormal = normalize(turn(aNormal / scale, c, s));
    vFace = vNormal;
    vAcross = vec3(1.0, 0.0, 0.0);
    vCard = aPosition.xy;
  }
  // The tint: darker and bluer to lighter and yellower foliage; the bark stays.
  vec3 shade = mix(vec3(0.82, 0.86, 0.92), vec3(1.12, 1.1, 0.9), aShape.z);
  vColour = aColour.rgb * mix(vec3(1.0), shade, aColour.a);
  vKind = floor(aShape.w);
  vAlpha = 2.0 * (aShape.w - vKind);
  vTint = aShape.z;
  gl_Position = uViewProjection * vec4(vRelative, 1.0);
  // The terrain writes its logarithmic depth per fragment, which costs early depth testing: the
  // trees, layer on layer of small triangles, write theirs per vertex instead (exact at the
  // vertices, interpolated within triangles a few metres across), so hidden fragments are never
  // shaded.
  if (uLogDepth > 0.0) gl_Position.z = (log2(1.0 + gl_Position.w) * uLogDepth - 1.0) * gl_Position.w;
}
