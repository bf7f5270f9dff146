// The forests' near trees (tree.vert, which lit them per vertex): the sun's shadow looked up once
// per fragment in the tree's cascade, and the shaded or the sunlit colour taken by its answer.
// Over uMeshFade the meshes dissolve into the far cards (tree_card.frag) by a dither in screen
// space: at each pixel one of the two is drawn, so neither a ring nor a double tree shows.
in vec3 vShaded;
in vec3 vSunlit;
in vec3 vShadow;
flat in float vCascade;
flat in float vShadowWeight;
flat in float vFade;

out vec4 fragColour;

// Interleaved gradient noise: a threshold in [0, 1) per pixel, even in every small area (the
// cards' dither is the same).
float dither() { return fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715)))); }

void main() {
  if (dither() < vFade) discard;
  float sun = 1.0;
  if (vCascade >= 0.0) sun = mix(1.0, texture(uShadowMap, vec4(vShadow.xy, vCascade, vShadow.z)), vShadowWeight);
  fragColour = vec4(mix(vShaded, vSunlit, sun), 1.0);  // depth: per vertex (tree.vert)
}
