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
uniform float uTime;  // seconds, for ripples
uniform float uLogDepth;  // 2 / log2(far + 1)

out vec4 fragColour;

void main() {
  vec3 n = normalize(vNormal);
  vec3 albedo = vColour;
  float shininess = 2.0;  // matte land
  float specularStrength = 0.02;
  // Per fragment, from the interpolated height: the coast runs smoothly across triangles.
  if (vHeight < 0.0) {
    // Gentle ripples: a few travelling waves perturb the flat normal.
    vec2 w = (vRelative.xz - uTileOffset.xz) * 0.35;  // tile-local: small numbers at any distance
    vec2 ripple = vec2(sin(w.x * 1.3 + uTime * 1.7) + sin(w.x * 0.7 + w.y * 1.1 + uTime * 1.1),
                       sin(w.y * 1.5 + uTime * 1.3) + sin(w.y * 0.6 - w.x * 0.9 + uTime * 0.9));
    n = normalize(vec3(ripple.x * 0.03, 1.0, ripple.y * 0.03));
    albedo = mix(vec3(0.10, 0.36, 0.50), vec3(0.02, 0.10, 0.24), clamp(-vHeight / 40.0, 0.0, 1.0));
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
