#include "core/flight/aircraft_mesh.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include "core/flight/flight_model.h"  // kGearHeight
#include "core/math/units.h"

namespace sky {

namespace {

using Ring = std::vector<glm::vec3>;  // a closed cross-section, or a single point (an apex)

const glm::vec3 kBody(0.80f, 0.81f, 0.83f);    // light grey
const glm::vec3 kAccent(0.90f, 0.33f, 0.12f);  // red-orange: spinner, wing tips, fin
const glm::vec3 kGlass(0.13f, 0.19f, 0.27f);   // canopy

glm::vec3 centroid(const Ring& r) {
  glm::vec3 sum(0.0f);
  for (const glm::vec3& p : r) sum += p;
  return sum / static_cast<float>(r.size());
}

class MeshBuilder {
 public:
  // Adds a flat triangle wound counter-clockwise seen from outside the part that `inside`
  // lies in (the parts are convex in each segment, so that decides the outside).
  void triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, const glm::vec3& inside, const glm::vec3& colour,
                std::uint8_t alpha = 255) {
    glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::dot(n, (a + b + c) / 3.0f - inside) < 0.0f) {
      std::swap(b, c);
      n = -n;
    }
    n = glm::normalize(n);
    for (const glm::vec3& p : {a, b, c}) {
      vertices_.push_back({p.x, p.y, p.z, n.x, n.y, n.z, channel(colour.r), channel(colour.g),
                           channel(colour.b), alpha});
    }
  }

  // Skins consecutive rings (all of one size, or single points at the ends) with segment i
  // coloured colours[i]; a ring of several points at either end is closed with a fan.
  void loft(const std::vector<Ring>& rings, const std::vector<glm::vec3>& colours) {
    for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
      const Ring& r0 = rings[i];
      const Ring& r1 = rings[i + 1];
      const glm::vec3 inside = (centroid(r0) + centroid(r1)) * 0.5f;
      const std::size_t n = std::max(r0.size(), r1.size());
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t k1 = (k + 1) % n;
        if (r0.size() == 1) {
          triangle(r0[0], r1[k], r1[k1], inside, colours[i]);
        } else if (r1.size() == 1) {
          triangle(r0[k], r0[k1], r1[0], inside, colours[i]);
        } else {
          triangle(r0[k], r0[k1], r1[k1], inside, colours[i]);
          triangle(r0[k], r1[k1], r1[k], inside, colours[i]);
        }
      }
    }
    cap(rings.front(), rings[1], colours.front());
    cap(rings.back(), rings[rings.size() - 2], colours.back());
  }

  std::vector<AircraftVertex> take() { return std::move(vertices_); }

 private:
  void cap(const Ring& end, const Ring& neighbour, const glm::vec3& colour) {
    if (end.size() < 3) return;  // an apex closes itself
    const glm::vec3 centre = centroid(end), inside = centroid(neighbour);
    for (std::size_t k = 0; k < end.size(); ++k) {
      triangle(centre, end[k], end[(k + 1) % end.size()], inside, colour);
    }
  }

  static std::uint8_t channel(float c) {
    return static_cast<std::uint8_t>(std::lround(glm::clamp(c, 0.0f, 1.0f) * 255.0f));
  }

  std::vector<AircraftVertex> vertices_;
};

// An octagonal (elliptical) fuselage section at station x: half width w, half height h,
// centred at height y; flat top, bottom and sides.
Ring fuselageSection(float x, float w, float h, float y) {
  Ring r;
  for (int k = 0; k < 8; ++k) {
    const float a = (22.5f + 45.0f * static_cast<float>(k)) * static_cast<float>(kPi) / 180.0f;
    r.push_back({x, y + h * std::sin(a), w * std::cos(a)});
  }
  return r;
}

// A diamond aerofoil: leading edge at x = le, chord c, thickest (t) at 30 % chord. The
// section lies across `thicknessAxis` (Y for wings, Z for the fin) at `span` along `spanAxis`.
struct Aerofoil {
  float le, chord, thickness;
};
Ring aerofoilSection(const Aerofoil& f, const glm::vec3& base, const glm::vec3& thicknessAxis) {
  const glm::vec3 nose = base + glm::vec3(f.le, 0.0f, 0.0f);
  const glm::vec3 thick = nose + glm::vec3(-0.3f * f.chord, 0.0f, 0.0f);
  const glm::vec3 tail = nose + glm::vec3(-f.chord, 0.0f, 0.0f);
  const glm::vec3 half = thicknessAxis * (0.5f * f.thickness);
  return {nose, thick + half, tail, thick - half};
}

Aerofoil lerp(const Aerofoil& a, const Aerofoil& b, float t) {
  return {glm::mix(a.le, b.le, t), glm::mix(a.chord, b.chord, t), glm::mix(a.thickness, b.thickness, t)};
}

// A wing or tailplane on both sides: root at `rootZ`, tip at `tipZ`, rising `dihedral` metres
// by the tip; the outer part from `accentFrom` (fraction of the span) is the accent colour.
void addLiftingSurface(MeshBuilder& mesh, const Aerofoil& root, const Aerofoil& tip, float rootZ,
                       float tipZ, float rootY, float dihedral, float accentFrom) {
  for (const float side : {1.0f, -1.0f}) {
    std::vector<Ring> rings;
    for (const float t : {0.0f, accentFrom, 1.0f}) {
      const glm::vec3 base(0.0f, rootY + dihedral * t, side * glm::mix(rootZ, tipZ, t));
      rings.push_back(aerofoilSection(lerp(root, tip, t), base, glm::vec3(0.0f, 1.0f, 0.0f)));
    }
    mesh.loft(rings, {kBody, kAccent});
  }
}

// A navigation lamp: a small octahedron of `radius` at `centre`, its colour its own light (alpha 0).
void addLamp(MeshBuilder& mesh, const glm::vec3& centre, float radius, const glm::vec3& colour) {
  const glm::vec3 axes[3] = {{radius, 0.0f, 0.0f}, {0.0f, radius, 0.0f}, {0.0f, 0.0f, radius}};
  for (const float sx : {1.0f, -1.0f}) {
    for (const float sy : {1.0f, -1.0f}) {
      for (const float sz : {1.0f, -1.0f}) {
        mesh.triangle(centre + sx * axes[0], centre + sy * axes[1], centre + sz * axes[2], centre, colour, 0);
      }
    }
  }
}

// A box from `lo` to `hi` (body axes), as a part of its own.
void addBox(MeshBuilder& mesh, const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& colour) {
  const auto face = [&](float x) { return Ring{{x, lo.y, lo.z}, {x, hi.y, lo.z}, {x, hi.y, hi.z}, {x, lo.y, hi.z}}; };
  mesh.loft({face(lo.x), face(hi.x)}, {colour});
}

// The fixed gear: a nose wheel and two main wheels on legs, their bottoms kGearHeight under the
// origin, where the flight model's wheels meet the ground.
void addGear(MeshBuilder& mesh) {
  const glm::vec3 kLeg(0.35f, 0.36f, 0.38f), kTyre(0.08f, 0.08f, 0.08f);
  const float bottom = -static_cast<float>(kGearHeight), axle = bottom + 0.25f;
  for (const float side : {1.0f, -1.0f}) {  // the main legs, from under the wings
    const float z = side * 1.3f;
    addBox(mesh, {0.15f, axle, z - 0.05f}, {0.3f, -0.3f, z + 0.05f}, kLeg);
    addBox(mesh, {-0.03f, bottom, z - 0.09f + 0.14f * side}, {0.48f, bottom + 0.5f, z + 0.09f + 0.14f * side}, kTyre);
  }
  addBox(mesh, {3.2f, axle, -0.04f}, {3.32f, -0.2f, 0.04f}, kLeg);  // the nose leg, under the cowling
  addBox(mesh, {3.05f, bottom, -0.07f}, {3.47f, bottom + 0.42f, 0.07f}, kTyre);
}

}  // namespace

std::vector<AircraftVertex> buildAircraftMesh() {
  MeshBuilder mesh;

  // Fuselage, nose (+x) to tail: spinner, cabin, tapering boom.
  mesh.loft({{glm::vec3(5.0f, 0.0f, 0.0f)},
             fuselageSection(4.5f, 0.30f, 0.30f, 0.0f),
             fuselageSection(3.6f, 0.55f, 0.60f, 0.05f),
             fuselageSection(2.0f, 0.70f, 0.78f, 0.10f),
             fuselageSection(0.0f, 0.70f, 0.80f, 0.10f),
             fuselageSection(-2.0f, 0.52f, 0.60f, 0.15f),
             fuselageSection(-4.2f, 0.22f, 0.30f, 0.30f),
             fuselageSection(-5.0f, 0.10f, 0.16f, 0.35f)},
            {kAccent, kBody, kBody, kBody, kBody, kBody, kBody});

  // Canopy: a glass bubble sitting in the top of the cabin.
  const auto canopySection = [](float x, float w, float h) {
    const float y = 0.72f;  // just under the cabin's roof
    return Ring{{x, y, -w}, {x, y + 0.7f * h, -0.7f * w}, {x, y + h, 0.0f}, {x, y + 0.7f * h, 0.7f * w},
                {x, y, w}, {x, y - 0.15f, 0.0f}};
  };
  mesh.loft({{glm::vec3(3.0f, 0.72f, 0.0f)}, canopySection(2.2f, 0.40f, 0.32f),
             canopySection(0.8f, 0.46f, 0.42f), canopySection(-0.4f, 0.36f, 0.26f),
             {glm::vec3(-1.3f, 0.80f, 0.0f)}},
            {kGlass, kGlass, kGlass, kGlass});

  // Main wings: low on the fuselage, tapered, slight sweep and dihedral, orange tips.
  addLiftingSurface(mesh, {1.5f, 2.2f, 0.32f}, {0.7f, 1.0f, 0.12f}, 0.5f, 5.0f, -0.25f, 0.35f, 0.78f);
  // Horizontal tailplanes.
  addLiftingSurface(mesh, {-3.6f, 1.3f, 0.14f}, {-4.2f, 0.7f, 0.06f}, 0.1f, 1.9f, 0.35f, 0.05f, 0.78f);

  // Tail fin: a vertical aerofoil from inside the boom up to 2.1 m, swept back.
  const Aerofoil finRoot{-3.3f, 1.7f, 0.16f}, finTip{-4.4f, 0.7f, 0.06f};
  const glm::vec3 across(0.0f, 0.0f, 1.0f);
  mesh.loft({aerofoilSection(finRoot, glm::vec3(0.0f, 0.3f, 0.0f), across),
             aerofoilSection(finTip, glm::vec3(0.0f, 2.1f, 0.0f), across)},
            {kAccent});

  addGear(mesh);

  // Navigation lamps: red on the left wing's tip, green on the right's, white at the tail.
  addLamp(mesh, glm::vec3(0.25f, 0.10f, 5.0f), 0.12f, glm::vec3(0.1f, 1.0f, 0.35f));
  addLamp(mesh, glm::vec3(0.25f, 0.10f, -5.0f), 0.12f, glm::vec3(1.0f, 0.12f, 0.08f));
  addLamp(mesh, glm::vec3(-5.0f, 0.35f, 0.0f), 0.10f, glm::vec3(1.0f, 1.0f, 1.0f));

  return mesh.take();
}

}  // namespace sky
