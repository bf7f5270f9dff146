// The plane's painted metal: matte-ish with a moderate highlight, lit and fogged like the
// terrain (lit_surface.glsl).
in vec3 vRelative;
in vec3 vNormal;
in vec3 vColour;
in float vLogZ;

out vec4 fragColour;

void main() {
  fragColour = fogged(phong(vColour, normalize(vNormal), vRelative, 24.0, 0.35), vRelative);
  gl_FragDepth = logDepth(vLogZ);
}
