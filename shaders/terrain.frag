// Phong lighting (ambient + Lambert diffuse + specular), shiny water, linear distance fog
// towards the sky behind the fragment (the sky cube map), and logarithmic depth.
in vec3 vRelative;
in vec3 vNormal;
in vec3 vColour;
in float vHeight;
in float vLogZ;

uniform vec3 uSunDirection;  // unit, towards the sun
uniform vec3 uSunColour;
uniform vec3 uAmbient;
uniform samplerCube uSky;  // fog colour: the sky behind the fragment (render/lighting.h)
uniform float uFogStart;
uniform float uFogEnd;
uniform vec3 uTileOffset;
uniform float uTime;         // seconds, wrapped to the waves' 60 s period
uniform float uWavePeriod;   // metres: the edge of a level-0 tile
uniform vec3 uShallowWater;  // core/terrain_colour.h
uniform vec3 uDeepWater;
uniform float uLogDepth;  // 2 / log2(far + 1)

out vec4 fragColour;

void main() {
  vec3 n = normalize(vNormal);
  vec3 albedo = vColour;
  float shininess = 2.0;  // matte land
  float specularStrength = 0.02;
  // Per fragment, from the interpolated height: the coast runs smoothly across triangles.
  if (vHeight < 0.0) {
    // Gentle ripples: travelling waves perturb the flat normal. Positions are tile-local (small
    // numbers at any distance), so every wave fits a whole number of times into a tile and
    // into 60 s: the pattern runs on across tile edges and the clock wraps without a jump.
    vec2 k = (vRelative.xz - uTileOffset.xz) * (6.2831853 / uWavePeriod);
    float t = uTime * (6.2831853 / 60.0);
    vec2 ripple = vec2(sin(19.0 * k.x + 16.0 * t) + sin(10.0 * k.x + 16.0 * k.y + 11.0 * t),
                       sin(21.0 * k.y + 12.0 * t) + sin(9.0 * k.y - 13.0 * k.x + 9.0 * t));
    n = normalize(vec3(ripple.x * 0.03, 1.0, ripple.y * 0.03));
    albedo = mix(uShallowWater, uDeepWater, clamp(-vHeight / 40.0, 0.0, 1.0));
    shininess = 64.0;
    specularStrength = 0.9;
  }
  vec3 l = normalize(uSunDirection);
  vec3 v = normalize(-vRelative);
  float diffuse = max(dot(n, l), 0.0);
  vec3 r = reflect(-l, n);
  float specular = specularStrength * pow(max(dot(v, r), 0.0), shininess) * step(0.0, dot(n, l));
  vec3 lit = albedo * (uAmbient + diffuse * uSunColour) + specular * uSunColour;

  float d = length(vRelative);
  float fog = clamp((uFogEnd - d) / (uFogEnd - uFogStart), 0.0, 1.0);
  fragColour = vec4(mix(texture(uSky, vRelative).rgb, lit, fog), 1.0);
  // Logarithmic depth (core/depth.h): exact enough from 1 m to the far plane at any altitude.
  // WebGL2 has no glClipControl, so reversed-Z with a float depth buffer is not portable;
  // writing the depth costs early-z, which this scene can afford.
  gl_FragDepth = log2(vLogZ) * uLogDepth * 0.5;
}
