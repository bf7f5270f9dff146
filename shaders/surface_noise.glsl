// Shared by terrain.frag (and prepended to it after lit_surface.glsl): periodic gradient noise for
// the ground's close-up detail and the sea's ripples. Positions come within a period of
// uWavePeriod metres (terrain.vert's vWave, whose per-patch origin is taken modulo the period in
// double on the CPU), so every lattice wraps with that period: the noise runs on seamlessly
// across patches at any distance from the origin, and 4096 m is too long to be seen repeating.

// A well-mixed 32-bit hash of a lattice corner (integer ops: the same bits on every GPU).
uint latticeHash(uvec2 corner, uint seed) {
  uint h = corner.x * 0x8da6b343u + corner.y * 0xd8163841u + seed * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

// The corner's gradient: two 16-bit halves of its hash, each -1..1.
vec2 latticeGradient(uvec2 corner, uint seed) {
  uint h = latticeHash(corner, seed);
  return vec2(float(h & 0xffffu), float(h >> 16)) * (2.0 / 65535.0) - 1.0;
}

// Gradient noise at `p` (in cells) of a lattice that wraps every `cells` cells, quintic-smooth:
// x the value (about -1..1), yz its gradient per cell. Gradient rather than value noise: it is
// zero at every corner, so its cells do not show as blocks.
vec3 gradientNoise(vec2 p, uint cells, uint seed) {
  p = mod(p, float(cells));
  vec2 i = floor(p), f = p - i;
  uvec2 c0 = uvec2(i) % cells, c1 = (c0 + 1u) % cells;
  vec2 ga = latticeGradient(c0, seed), gb = latticeGradient(uvec2(c1.x, c0.y), seed);
  vec2 gc = latticeGradient(uvec2(c0.x, c1.y), seed), gd = latticeGradient(c1, seed);
  float va = dot(ga, f), vb = dot(gb, f - vec2(1.0, 0.0)), vc = dot(gc, f - vec2(0.0, 1.0)), vd = dot(gd, f - 1.0);
  vec2 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  vec2 du = 30.0 * f * f * (f * (f - 2.0) + 1.0);
  float k = va - vb - vc + vd;
  vec2 g = ga + u.x * (gb - ga) + u.y * (gc - ga) + u.x * u.y * (ga - gb - gc + gd) + du * (u.yx * k + vec2(vb, vc) - va);
  return 1.4 * vec3(va + u.x * (vb - va) + u.y * (vc - va) + u.x * u.y * k, g);
}

// From one octave to the next: an integer matrix (x sqrt(5), turned by 26.6 degrees), so the
// octaves' lattices do not line up and a whole period still maps onto whole periods.
vec2 nextOctave(vec2 p) { return vec2(2.0 * p.x - p.y, p.x + 2.0 * p.y); }
// The same turn (without the scale) applied to a gradient found in the next octave's axes,
// back into the first octave's: the transpose of the rotation.
vec2 fromOctave(vec2 g, vec2 axis) { return vec2(axis.x * g.x + axis.y * g.y, -axis.y * g.x + axis.x * g.y); }

// How much of an octave of `cellMetres` to keep where a pixel covers `footprintMetres`: all of it
// down to 4 pixels a cell, none below 2 (finer than that it would only shimmer).
float octaveFade(float cellMetres, float footprintMetres) {
  return clamp(0.5 * cellMetres / max(footprintMetres, 1e-6) - 1.0, 0.0, 1.0);
}
