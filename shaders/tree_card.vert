// The forests' far trees (render/tree_renderer.h): one upright card a tree, turned to face the
// eye, whose outline tree_card.frag cuts; the instances are tree.vert's. From 350 m on a tree is
// a few pixels tall, so its shadow and its air are taken here, once a corner: the colours of its
// foliage facing away from the sun and facing it, and the air to it; the fragments take between
// the two by the rounded normal the outline gives, shade the foot and the trunk, and only then
// look through the air (shading what the air scattered in would tint the haze itself).
layout(location = 0) in vec3 aPosition;  // the card: x in [-1, 1], y in [0, 1]
layout(location = 3) in vec4 aTree;      // foot minus camera (metres, computed in double), height
// Crown radius, yaw (radians), tint 0..1, and the kind (0 conifer, 1 broadleaf) plus half the
// tree's opacity (the cards thin out: render/tree_renderer.cpp).
layout(location = 4) in vec4 aShape;

uniform mat4 uViewProjection;  // projection * rotation-only view (camera at the origin)
uniform vec4 uMeshFade;        // metres from the eye: the meshes fade out from x to y, the cards from z to w

out vec2 vCard;   // across (-1..1) and up (0..1) the card
flat out vec2 vFace;    // the card's normal (horizontal, towards the eye), x and z
flat out float vKind;
flat out vec2 vDrawn;   // the dither's thresholds [x, y) at which the card is drawn
out vec3 vShaded;  // the foliage facing away from the sun, and facing it (in the shadow found here), lit
out vec3 vSunlit;
out vec3 vThrough;    // the air to the corner: lit_surface.glsl's Air
out vec3 vInscatter;
out vec3 vSky;
out float vEdge;
flat out vec3 vBark;  // the trunk's colour over the foliage's (before the tint), for the fragments

const vec3 kBark = vec3(0.30, 0.22, 0.15);
const vec3 kNeedles = vec3(0.086, 0.19, 0.094);
const vec3 kLeaves = vec3(0.13, 0.24, 0.094);

void main() {
  // Upright, facing the eye: its x across the line of sight, mirrored for half of the trees.
  vec2 toEye = length(aTree.xz) > 1e-3 ? normalize(-aTree.xz) : vec2(0.0, 1.0);
  vec3 across = vec3(toEye.y, 0.0, -toEye.x);
  float mirror = sin(aShape.y) < 0.0 ? -1.0 : 1.0;
  vCard = vec2(aPosition.x * mirror, aPosition.y);
  vFace = toEye;
  vec3 relative = aTree.xyz + across * (aPosition.x * aShape.x) + vec3(0.0, aPosition.y * aTree.w, 0.0);
  gl_Position = uViewProjection * vec4(relative, 1.0);
  gl_Position.z = (log2(1.0 + gl_Position.w) * uLogDepth - 1.0) * gl_Position.w;  // as tree.vert's

  vKind = floor(aShape.w);
  // The foliage's colour, tinted (darker and bluer to lighter and yellower).
  vec3 shade = mix(vec3(0.82, 0.86, 0.92), vec3(1.12, 1.1, 0.9), aShape.z);
  vec3 foliage = vKind < 0.5 ? kNeedles : kLeaves;
  vec3 albedo = foliage * shade;
  vBark = kBark / foliage;
  float d = length(aTree.xyz);
  float meshOut = clamp((d - uMeshFade.x) / (uMeshFade.y - uMeshFade.x), 0.0, 1.0);
  float cardOut = clamp((d - uMeshFade.z) / (uMeshFade.w - uMeshFade.z), 0.0, 1.0);
  vDrawn = vec2(cardOut, min(meshOut, 2.0 * (aShape.w - vKind)));
  // The sun's share at the corner: one lookup in the cascade that holds the tree's crown.
  float weight, sun = 1.0;
  int cascade = cascadeHolding(aTree.xyz + vec3(0.0, 0.6 * aTree.w, 0.0), weight);
  if (cascade >= 0) {
    vec3 m = shadowCoord(cascade, relative, vec3(toEye.x, 0.0, toEye.y), 0.5);
    sun = mix(1.0, texture(uShadowMap, vec4(m.xy, float(cascade), m.z)), weight);
  }
  Air air = airTo(relative);
  vThrough = air.through;
  vInscatter = air.inscatter;
  vSky = air.sky;
  vEdge = air.edge;
  vShaded = albedo * uAmbient;
  vSunlit = albedo * (uAmbient + sun * uSunColour);
}
