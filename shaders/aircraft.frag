// The plane's painted metal: matte-ish with a moderate highlight, lit and fogged like the
// terrain (lit_surface.glsl); its navigation lamps shine in their own colours.
in vec3 vRelative;
in vec3 vNormal;
in vec3 vColour;
in float vLamp;
in float vLogZ;

out vec4 fragColour;

void main() {
  vec3 lit = vLamp > 0.5 ? vColour : phong(vColour, normalize(vNormal), vRelative, 24.0, 0.35);
  fragColour = fogged(lit, vRelative);
  gl_FragDepth = logDepth(vLogZ);
}
