// The shadow pass (render/shadow_maps.h): the casters' depth as the sun sees them, with the
// vertex shader of what is drawn (terrain.vert, aircraft.vert) and nothing to colour.
void main() {}
