// The player's plane as a procedural low-poly mesh (no model files): a lofted fuselage with a
// canopy, wings with dihedral, horizontal tailplanes and a tail fin, its navigation lamps,
// about 280 triangles.
//
// Body axes as in flight_model.h: +X the nose, +Y the top, +Z the right wing; metres, centred
// near the wing so the plane turns about a sensible point. About 10 m long and 10 m in span.
// Flat shaded: three vertices per triangle, each with its face's unit normal, wound
// counter-clockwise seen from outside (GL's front faces). Every part is a closed solid.
#pragma once

#include <cstdint>
#include <vector>

namespace sky {

// One vertex as uploaded to the GPU (TerrainVertex's layout without its coarse height):
// position, unit normal, display-RGB colour; alpha 255 for the painted plane, 0 for the
// navigation lamps (red on the left wing's tip, green on the right's, white at the tail), which
// shine with their own colour, unlit. 28 bytes.
struct AircraftVertex {
  float px, py, pz;
  float nx, ny, nz;
  std::uint8_t r, g, b, a;
};
static_assert(sizeof(AircraftVertex) == 28, "AircraftVertex is uploaded as is");

// A triangle list: vertices[3 * i .. 3 * i + 2] is triangle i.
std::vector<AircraftVertex> buildAircraftMesh();

}  // namespace sky
