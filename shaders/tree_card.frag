// The forests' far trees' cards (tree_card.vert): the outline cut, and a rounded normal that
// takes between the corners' shaded and sunlit colours by how it faces the sun, darker towards
// the foot; the trunk in the bark's share of that; then the air to the corner over it. They dissolve in from the meshes and away at
// the bands' end by tree.frag's dither.
in vec2 vCard;
flat in vec2 vFace;
flat in float vKind;
flat in vec2 vDrawn;
in vec3 vShaded;
in vec3 vSunlit;
in vec3 vThrough;
in vec3 vInscatter;
in vec3 vSky;
in float vEdge;
flat in vec3 vBark;

out vec4 fragColour;

float dither() { return fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715)))); }

void main() {
  float t = dither();
  if (t < vDrawn.x || t >= vDrawn.y) discard;
  // The outline: a conifer's stacked tiers, or a broadleaf's round crown on its trunk.
  float u = abs(vCard.x), v = vCard.y;
  bool trunk = false, crown = false;
  vec2 around;
  if (vKind < 0.5) {
    float y = (v - 0.12) / 0.88;
    float width = (1.0 - y) * (0.78 + 0.22 * (1.0 - fract(y * 4.0 + 0.1)));
    crown = y >= 0.0 && u < width;
    trunk = !crown && v < 0.3 && u < 0.15;
    around = vec2(vCard.x / max(width, 0.2), 0.5);
  } else {
    vec2 e = vec2(vCard.x / 0.95, (v - 0.62) / 0.34);
    float lumps = 1.0 + 0.08 * sin(9.0 * atan(e.y, e.x));
    crown = dot(e, e) < lumps * lumps;
    trunk = !crown && v < 0.62 && u < 0.09;
    around = e;
  }
  if (!crown && !trunk) discard;
  // A rounded normal over the card (as if the crown were a solid of this outline).
  vec3 face = vec3(vFace.x, 0.0, vFace.y), across = vec3(vFace.y, 0.0, -vFace.x);
  float r2 = min(dot(around, around), 1.0);
  vec3 n = normalize(across * around.x + vec3(0.0, 0.35 + 0.5 * around.y, 0.0) + face * sqrt(1.0 - r2));
  vec3 lit = mix(vShaded, vSunlit, max(dot(n, normalize(uSunDirection)), 0.0));
  lit *= trunk ? vBark : vec3(0.75 + 0.25 * v);
  fragColour = vec4(seenThrough(lit, Air(vThrough, vInscatter, vSky, vEdge)), 1.0);  // depth: per vertex
}
