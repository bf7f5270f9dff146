// The night: the moon (where it stands, how much of it is lit, its light on the land) and the
// stars' sky, for the time of day and the moon's age; and the light that leads the scene (the
// sun by day, the moon once the sun is down), which the terrain's lighting and the shadows take.
//
// The moon keeps to the sun's path (sky_model.h: a mid-latitude place at the equinox), as far
// behind the sun as its age is a share of the month (a quarter of the circle a week), and off that path by its declination
// (the ecliptic's tilt, 23.4 degrees, at its longitude from the sun): so a spring evening's half
// moon rides high and sets after midnight, as it does. Its phase is the geometry's: the shader
// lights the moon's disc from the sun's direction.
//
// The moon's light is the eye's, not the photometer's: the land under a full moon is shown dim
// and blue (the night vision of the eye adapted to the dark), not 1 / 400000 of the sun.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/sky/sky_model.h"

namespace sky {

inline constexpr double kSynodicMonth = 29.530589;  // days from new moon to new moon
inline constexpr double kDefaultMoonAge = 10.0;     // a waxing gibbous: up from the afternoon to 3 in the morning

struct Moon {
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit, towards the moon
  float illuminated = 0.0f;                // the lit share of its disc: 0 new, 0.5 a quarter, 1 full
  glm::vec3 light{0.0f};                   // its light on the land (display RGB): dims as it sets
};

// The moon at `hours` on the day its age is `ageDays` (days since the new moon, any number:
// taken modulo the month).
Moon moonAt(double hours, double ageDays);

// The light that leads the scene: its direction (the lighting's and the shadows'), its colour
// and the ambient. The sun while it outshines the moon; after sunset the moon, which fades in
// over the first half hour of the dusk and adds the sky it lights to the ambient.
struct KeyLight {
  glm::vec3 direction{0.0f, 1.0f, 0.0f};
  glm::vec3 colour{0.0f};
  glm::vec3 ambient{0.0f};
  bool moon = false;
};
KeyLight keyLight(const SkyState& sun, const Moon& moon);

// The light the clouds are lit by, as a SkyState for the cube map's bake (sky_cubemap.h's
// withCloudsAndSun): `sun` itself while the sun leads, the moon's direction, light and ambient
// once it does (its disc then a faint glow under the moon the sky's shader draws).
SkyState cloudLight(const SkyState& sun, const Moon& moon);

// How much the stars show, 0 by day to 1 at night (the sky's own brightness and the clouds hide
// them further, per pixel: shaders/sky.frag).
float starVisibility(const glm::vec3& sunDirection);

// World directions to the stars' frame at `hours`: the stars are fixed in that frame, which
// turns about the celestial pole once a day (east to west, as the sun goes).
glm::mat3 worldToStars(double hours);

}  // namespace sky
