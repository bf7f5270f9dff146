// A runway light's glow: bright at its centre, fading to its point's edge; added to what is
// behind it.
in vec3 vColour;

out vec4 fragColour;

void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(p, p);
  if (r2 > 1.0) discard;
  fragColour = vec4(vColour * exp(-3.0 * r2), 1.0);
}
