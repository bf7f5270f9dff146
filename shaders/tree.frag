// The forests' trees (tree.vert): lit and fogged like the terrain (lit_surface.glsl), receiving
// its shadows. The near meshes dissolve into the far cards over uMeshFade.xy metres, and the
// cards dissolve away over uMeshFade.zw, by a dither in screen space: at each pixel one of the two
// is drawn, so neither a ring nor a double tree shows.
in vec3 vRelative;
in vec3 vNormal;
in vec3 vColour;
in vec2 vCard;
in vec3 vAcross;
in vec3 vFace;
in float vKind;
in float vTint;
in float vAlpha;

uniform bool uCard;
uniform vec4 uMeshFade;  // metres: the meshes fade out from x to y, the cards from z to w

out vec4 fragColour;

// Interleaved gradient noise: a threshold in [0, 1) per pixel, even in every small area.
float dither() { return fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715)))); }

const vec3 kBark = vec3(0.30, 0.22, 0.15);
const vec3 kNeedles = vec3(0.086, 0.19, 0.094);
const vec3 kLeaves = vec3(0.13, 0.24, 0.094);

void main() {
  float d = length(vRelative);
  float meshOut = clamp((d - uMeshFade.x) / (uMeshFade.y - uMeshFade.x), 0.0, 1.0);
  float t = dither();
  vec3 albedo = vColour, n = normalize(vNormal);
  if (!uCard) {
    if (t < meshOut) discard;
  } else {
    float cardOut = clamp((d - uMeshFade.z) / (uMeshFade.w - uMeshFade.z), 0.0, 1.0);
    if (t >= meshOut || t < cardOut || t >= vAlpha) discard;
    // The outline: a conifer's stacked tiers, or a broadleaf's round crown on its trunk.
    float u = abs(vCard.x), v = vCard.y;
    bool trunk = false, crown = false;
    vec3 around;
    if (vKind < 0.5) {
      float y = (v - 0.12) / 0.88;
      float width = (1.0 - y) * (0.78 + 0.22 * (1.0 - fract(y * 4.0 + 0.1)));
      crown = y >= 0.0 && u < width;
      trunk = !crown && v < 0.3 && u < 0.15;
      around = vec3(vCard.x / max(width, 0.2), 0.5, 0.0);
    } else {
      vec2 e = vec2(vCard.x / 0.95, (v - 0.62) / 0.34);
      float lumps = 1.0 + 0.08 * sin(9.0 * atan(e.y, e.x));
      crown = dot(e, e) < lumps * lumps;
      trunk = !crown && v < 0.62 && u < 0.09;
      around = vec3(e.x, e.y, 0.0);
    }
    if (!crown && !trunk) discard;
    // A rounded normal over the card (as if the crown were a solid of this outline).
    vec3 face = vFace;  // the card faces the eye
    float r2 = min(dot(around.xy, around.xy), 1.0);
    n = normalize(vAcross * around.x + vec3(0.0, 1.0, 0.0) * (0.35 + 0.5 * around.y) + face * sqrt(1.0 - r2));
    vec3 shade = mix(vec3(0.82, 0.86, 0.92), vec3(1.12, 1.1, 0.9), vTint);
    albedo = trunk ? kBark : (vKind < 0.5 ? kNeedles : kLeaves) * shade * (0.75 + 0.25 * v);
  }
  fragColour = fogged(phong(albedo, n, vRelative, 8.0, 0.04), vRelative);  // depth: per vertex (tree.vert)
}
