// The sky cube around the camera. The view has no translation (camera-relative rendering), so
// the sky never comes nearer; z = w puts every vertex on the far plane (depth 1.0), and with
// GL_LEQUAL the sky fills only the pixels the terrain and the plane left empty.
layout(location = 0) in vec3 aPosition;  // a corner of the unit cube

uniform mat4 uViewProjection;  // projection * rotation-only view

out vec3 vDirection;  // cube map lookup direction, world axes

void main() {
  vDirection = aPosition;
  gl_Position = (uViewProjection * vec4(aPosition, 1.0)).xyww;
}
