// The player's plane, drawn relative to the camera: uModel = T * R with T the plane's
// offset from the camera (computed in double on the CPU) and R its orientation.
layout(location = 0) in vec3 aPosition;  // metres, body axes (+x nose, +y top, +z right wing)
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;

uniform mat4 uViewProjection;  // projection * rotation-only view (camera at the origin)
uniform mat4 uModel;
uniform mat3 uNormalMatrix;    // transpose(inverse(mat3(uModel))), computed on the CPU

out vec3 vRelative;  // position relative to the camera (lighting, fog)
out vec3 vNormal;
out vec3 vColour;
out float vLamp;     // 1 on a navigation lamp (its own light), 0 on the painted plane
out float vLogZ;     // 1 + clip w, for the logarithmic depth (lit_surface.glsl)

void main() {
  vRelative = (uModel * vec4(aPosition, 1.0)).xyz;
  vNormal = uNormalMatrix * aNormal;
  vColour = aColour.rgb;
  vLamp = 1.0 - aColour.a;
  gl_Position = uViewProjection * vec4(vRelative, 1.0);
  vLogZ = 1.0 + gl_Position.w;
}
