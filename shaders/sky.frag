// The baked sky (core/sky_cubemap.h): its horizon is the fog colour all round.
in vec3 vDirection;

uniform samplerCube uSky;

out vec4 fragColour;

void main() {
  fragColour = vec4(texture(uSky, vDirection).rgb, 1.0);
}
