// The popping test's terrain shading (desktop test o): the surface as drawn and nothing else.
// Facet normals from the screen-space derivatives of the (morphed) position and colour bands
// from the (morphed) height, so every change between two frames is a change of geometry, which
// the level-of-detail morph must keep continuous. (terrain.frag shades with the vertex normals
// and colours, which the morph does not blend: those change at once when a patch changes level.)
in vec3 vRelative;
in float vHeight;
in float vLogZ;

out vec4 fragColour;

void main() {
  vec3 n = normalize(cross(dFdy(vRelative), dFdx(vRelative)));
  if (n.y < 0.0) n = -n;
  vec3 albedo = vec3(0.5 + 0.4 * sin(vHeight * 0.2), 0.6, 0.4);
  if (vHeight < 0.0) {  // the sea, flat and still
    n = vec3(0.0, 1.0, 0.0);
    albedo = vec3(0.1, 0.2, 0.5);
  }
  fragColour = fogged(phong(albedo, n, vRelative, 2.0, 0.02), vRelative);
  gl_FragDepth = logDepth(vLogZ);
}
