// The forests' trees, instanced (render/tree_renderer.h): a mesh in the trees' unit space
// (core/terrain/tree_mesh.h: y from foot to top, x and z in crown radii) scaled by each tree's
// height and crown, turned by its yaw and put at its foot, relative to the camera; or (uCard)
// the crossed cards of the far trees, whose outline tree.frag cuts.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;  // sRGB; alpha 1: foliage, 0: bark
layout(location = 3) in vec4 aTree;    // foot minus camera (metres, computed in double), height
layout(location = 4) in vec4 aShape;   // crown radius, yaw (radians), tint 0..1, kind (0 conifer, 1 broadleaf)

uniform mat4 uViewProjection;  // projection * rotation-only view (camera at the origin)
uniform bool uCard;

out vec3 vRelative;  // position relative to the camera (lighting, fog)
out vec3 vNormal;
out vec3 vColour;
out vec2 vCard;      // the cards: across (-1..1) and up (0..1) the card
out vec3 vAcross;    // the cards: the card's horizontal axis and its face's normal, world axes
out vec3 vFace;
out float vKind;
out float vTint;
out float vLogZ;     // 1 + clip w, for the logarithmic depth (lit_surface.glsl)

vec3 turn(vec3 v, float c, float s) { return vec3(c * v.x - s * v.z, v.y, s * v.x + c * v.z); }

void main() {
  float c = cos(aShape.y), s = sin(aShape.y);
  vec3 scale = vec3(aShape.x, aTree.w, aShape.x);
  vRelative = aTree.xyz + turn(aPosition * scale, c, s);
  vNormal = normalize(turn(aNormal / scale, c, s));
  // The tint: darker and bluer to lighter and yellower foliage; the bark stays.
  vec3 shade = mix(vec3(0.82, 0.86, 0.92), vec3(1.12, 1.1, 0.9), aShape.z);
  vColour = aColour.rgb * mix(vec3(1.0), shade, aColour.a);
  vKind = aShape.w;
  vTint = aShape.z;
  vFace = turn(aNormal, c, s);
  vAcross = cross(vec3(0.0, 1.0, 0.0), vFace);
  vCard = vec2(dot(aPosition, cross(vec3(0.0, 1.0, 0.0), aNormal)), aPosition.y);
  gl_Position = uViewProjection * vec4(vRelative, 1.0);
  vLogZ = 1.0 + gl_Position.w;
}
