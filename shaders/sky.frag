// The baked sky (core/sky_cubemap.h): its horizon is the fog colour all round. Over it, drawn
// here per pixel (too fine for the cube map's texels), the stars and the moon (core/sky/night.h):
// both behind the clouds (the cube map's alpha), the stars only where the sky is dark enough.
in vec3 vDirection;

uniform samplerCube uSky;
uniform vec3 uSunDirection;   // unit: the moon's phase is the sun's light on its sphere
uniform vec3 uMoonDirection;  // unit
uniform mat3 uWorldToStars;   // the stars' frame, turning about the pole once a day
uniform float uStars;         // 0 by day .. 1 at night
uniform float uPixelAngle;    // radians across a pixel

out vec4 fragColour;

const float kMoonRadius = 0.012;  // radians: about three times the real moon, to be seen on a small screen
const float kStarCells = 180.0;   // cells along a cube face of the stars' frame, a star or none in each
const float kStarShare = 0.08;    // of the cells with a star

uvec3 hash3(uvec3 v) {  // a small integer hash (PCG-like), the same on every GPU
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  return v;
}

// The light of the star in the cell `d` (unit, stars' frame) falls in: a point spread over a pixel.
float starLight(vec3 d) {
  vec3 a = abs(d);
  int face = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  float major = face == 0 ? d.x : (face == 1 ? d.y : d.z);
  vec2 uv = (face == 0 ? d.yz : (face == 1 ? d.xz : d.xy)) / abs(major);  // -1..1 on the face
  vec2 cell = floor((uv * 0.5 + 0.5) * kStarCells);
  uvec3 h = hash3(uvec3(uvec2(cell), uint(face) * 2u + (major > 0.0 ? 1u : 0u)));
  vec3 r = vec3(h & 0xffffu) / 65535.0;
  if (r.z > kStarShare) return 0.0;
  vec2 at = ((cell + 0.2 + 0.6 * r.xy) / kStarCells) * 2.0 - 1.0;  // kept off the cell's edges
  vec3 star = face == 0 ? vec3(major, at) : (face == 1 ? vec3(at.x, major, at.y) : vec3(at, major));
  float off = length(normalize(star) - d) / uPixelAngle;  // pixels from the star
  float magnitude = float((h.x >> 16u) & 0xffu) / 255.0;
  float brightness = 0.2 + 0.8 * pow(magnitude, 5.0);  // many faint, a few bright
  return brightness * exp(-off * off * 1.4);
}

// The moon's disc over the sky: lit on its sun side (the phase), a little of the earth's light
// on the rest; its seas a shade darker. The share of the pixel it covers in .a.
vec4 moonDisc(vec3 d) {
  float off = acos(clamp(dot(d, uMoonDirection), -1.0, 1.0));
  float cover = 1.0 - smoothstep(kMoonRadius - uPixelAngle, kMoonRadius, off);
  if (cover <= 0.0) return vec4(0.0);
  vec3 east = normalize(cross(uMoonDirection, vec3(0.0, 1.0, 0.0)) + vec3(1e-4, 0.0, 0.0));
  vec3 north = cross(east, uMoonDirection);
  vec2 xy = vec2(dot(d, east), dot(d, north)) / kMoonRadius;
  float z = sqrt(max(1.0 - dot(xy, xy), 0.0));
  vec3 normal = xy.x * east + xy.y * north - z * uMoonDirection;  // the face turned to the earth
  float lit = smoothstep(-0.05, 0.12, dot(normal, uSunDirection));
  float seas = 0.78 + 0.22 * smoothstep(0.1, 0.5, length(xy - vec2(0.25, 0.2))) * smoothstep(0.15, 0.45, length(xy + vec2(0.3, 0.1)));
  vec3 colour = vec3(0.96, 0.94, 0.88) * seas * lit + vec3(0.03, 0.035, 0.045);
  return vec4(colour, cover);
}

void main() {
  vec3 d = normalize(vDirection);
  vec4 sky = texture(uSky, d);
  vec3 colour = sky.rgb;
  float clear = (1.0 - sky.a) * smoothstep(-0.005, 0.02, d.y);  // not behind the clouds, nor below the horizon
  if (uStars > 0.0 && clear > 0.0) {
    float dark = 1.0 - smoothstep(0.10, 0.35, dot(colour, vec3(0.2126, 0.7152, 0.0722)));
    colour += vec3(0.92, 0.95, 1.0) * starLight(normalize(uWorldToStars * d)) * uStars * dark * clear;
  }
  vec4 moon = moonDisc(d);
  // Over the sky by day (a pale disc), bright at night.
  colour = mix(colour, max(colour, moon.rgb), moon.a * clear);
  fragColour = vec4(colour, 1.0);
}
