// Airfields: runways the world places itself (the continents), deterministic from the seed and
// the same on every target. The land is cut into square cells of kCell metres; each cell holds at
// most one airfield, chosen from a few hashed candidates (centre, heading, length) as the one on
// the flattest land: all its footprint above the sea, its heights within kRoughest metres of each
// other, the land around it close to its level. Centres keep kMargin from their cell's edges, so
// no two airfields' ground ever overlaps.
//
// The height function levels the ground under each one (Terrain::sampleAtLevel, buildTile and
// sampleGrid all apply levelGround): flat at the airfield's elevation over the runway and its
// shoulders, blending smoothly (C1: normals stay continuous) into the land over kBlend metres.
// The weight is a function of (x, z) alone, the same at every level of detail, so the tiles,
// their coarse heights, the collision and the LOD agree. Forests keep out of a clearing around it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/math/noise.h"

namespace sky {

namespace airfield {
inline constexpr double kCell = 20000.0;      // metres on a side of a cell (one airfield at most)
inline constexpr double kMargin = 3000.0;     // metres from a cell's edge no centre comes nearer
inline constexpr double kShortest = 600.0;    // metres of runway
inline constexpr double kLongest = 2000.0;
inline constexpr double kShoulder = 60.0;     // metres of flat ground beyond the runway's sides and ends
inline constexpr double kBlend = 300.0;       // metres from the flat to the untouched land
inline constexpr double kClearingEnds = 500.0;  // metres beyond the runway's ends kept clear of trees (the approach)
inline constexpr double kClearingSides = 160.0; // and beyond its sides
inline constexpr double kLowest = 8.0;        // metres: no footprint sample lower (the sea, the beach)
inline constexpr double kHighest = 1600.0;    // and none higher (under the tree line, flyable air)
inline constexpr double kRoughest = 24.0;     // metres between the footprint's highest and lowest samples
inline constexpr double kSurrounding = 45.0;  // metres the land at the blend's outer edge may differ from the flat
inline constexpr int kCandidates = 12;        // hashed tries per cell
// The most an airfield reaches from its centre (levelled ground and clearing alike).
inline constexpr double kReach = kLongest / 2 + kClearingEnds + kBlend;
}  // namespace airfield

struct Airfield {
  std::int64_t cellX = 0, cellZ = 0;  // its cell
  glm::dvec2 centre{0.0};             // world (x, z) of the runway's middle, metres
  glm::dvec2 along{0.0, -1.0};        // unit (x, z) along the runway, towards its lower-numbered heading
  int headingDegrees = 0;             // 0..179: the compass heading of `along` (0 north, 90 east)
  double length = 1000.0, width = 30.0;  // metres of runway
  double elevation = 0.0;             // metres: the levelled ground
  glm::dvec2 across() const { return {-along.y, along.x}; }
  // The runway's numbers, "09/27": the compass headings of its two ends in tens of degrees.
  int lowNumber() const;  // 1..18
  std::string runwayName() const;
};

// Where a flight lined up on the field's runway starts (the map's click): its wheels on the
// centre line kLineUpInset metres past the threshold of the end `along` leaves from, at the
// field's elevation, facing along it (the runway lowNumber()); the heading in the flight model's
// radians (0 along +x, pi/2 along +z).
inline constexpr double kLineUpInset = 30.0;
struct RunwayStart {
  glm::dvec3 wheels{0.0};
  double headingRadians = 0.0;
};
RunwayStart lineUp(const Airfield& field);

// The airfield's name (a place name made of two or three syllables from the seed and its cell).
std::string airfieldName(std::uint32_t seed, const Airfield& field);
// Its name and runway, as the HUD, the map and the stats write them: "Lindunis 18/36".
inline std::string runwayLabel(std::uint32_t seed, const Airfield& field) { return airfieldName(seed, field) + " " + field.runwayName(); }

// How much of the airfield's flat there is at (x, z): 1 on the runway and its shoulders, falling
// smoothly to 0 kBlend beyond, with its gradient (per metre).
struct FlatWeight {
  double weight = 0.0, ddx = 0.0, ddz = 0.0;
};
FlatWeight flatWeight(const Airfield& field, double x, double z);
// Where (x, z) lies on the field: metres along the runway from its centre and across it from the
// centre line; paved on the runway's strip, flat on the levelled ground (runway and shoulders).
struct RunwayPlace {
  double along = 0.0, across = 0.0;
  bool paved = false, flat = false;
};
RunwayPlace runwayPlace(const Airfield& field, double x, double z);
// True inside the clearing no tree grows in.
bool inClearing(const Airfield& field, double x, double z);
// The ground at (x, z) levelled towards the field: height and gradient of `land` blended to the
// field's elevation by flatWeight.
NoiseSample levelGround(const Airfield& field, double x, double z, const NoiseSample& land);
// The same from a weight found before (one weight for several heights at a point).
NoiseSample levelGround(const FlatWeight& weight, double elevation, const NoiseSample& land);

class Airfields {
 public:
  // The unlevelled land the placement judges (a coarse level of it is enough: the flat hides
  // the detail under it).
  using Land = std::function<double(double x, double z)>;
  explicit Airfields(std::uint32_t seed);

  // The airfields whose reach (kReach) touches the rectangle [minX, maxX] x [minZ, maxZ], in
  // cell order. Cells are decided once and kept (a few bytes each; cleared when many), safe to
  // ask from any thread.
  void near(const Land& land, double minX, double minZ, double maxX, double maxZ, std::vector<Airfield>& out) const;
  // The airfield of cell (cx, cz), if it has one.
  bool inCell(const Land& land, std::int64_t cx, std::int64_t cz, Airfield& out) const;
  // The cell's airfield decided afresh (what inCell keeps).
  static bool place(std::uint32_t seed, const Land& land, std::int64_t cx, std::int64_t cz, Airfield& out);

 private:
  struct Cache;
  std::uint32_t seed_;
  std::shared_ptr<Cache> cache_;
};

}  // namespace sky
