// The sky: one triangle that covers the screen at the far plane (z = w, depth 1.0), so with
// GL_LEQUAL it fills only the pixels the terrain and the plane left empty. Each corner looks
// up the cube map along its view ray: the inverse of projection * rotation-only view (no
// translation: the sky never comes nearer). A cube around the camera would cross the camera's
// plane, and software rasterisers (SwiftShader in the page) clip such triangles badly.
layout(location = 0) in vec2 aCorner;  // normalised device coordinates

uniform mat4 uInverseViewProjection;

out vec3 vDirection;  // cube map lookup direction, world axes (not normalised)

void main() {
  // Homogeneous, not divided by w: linear across the screen, so the interpolation is exact,
  // and w > 0 on the far plane keeps its sense.
  vDirection = (uInverseViewProjection * vec4(aCorner, 1.0, 1.0)).xyz;
  gl_Position = vec4(aCorner, 1.0, 1.0);
}
