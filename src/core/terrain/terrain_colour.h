// Terrain colours (sRGB, 0..1), one set of functions per preset (terrain_preset.h).
// classic: height bands with smooth blends (the original design's table): water below 0 m, sand
// 0-2 m, grass 2-30 m, rock 30-50 m, snow above 50 m. Steep slopes show rock.
// continents: beaches, then grassland from dry to lush and forest by moisture, alpine meadow above
// the tree line, rock on steep slopes and high up, snow on the high peaks only.
// The vertices carry the land colour (the ground under the sand); the beach is drawn over it per
// fragment from the interpolated height, slope and moisture (shaders/terrain.frag has the same
// formulas as the Beach and Sand functions here), so its band keeps its width at every level of
// detail. The whole colour is mix(land, sand, beach), which these tests check.
#pragma once

#include <glm/vec3.hpp>

#include "core/terrain/classic_kernel.h"  // ClassicColourTable

namespace sky {

namespace colours {
inline constexpr glm::vec3 kDeepWater{0.04f, 0.16f, 0.32f};
inline constexpr glm::vec3 kShallowWater{0.10f, 0.36f, 0.50f};
inline constexpr glm::vec3 kSand{0.80f, 0.74f, 0.52f};
inline constexpr glm::vec3 kGrass{0.24f, 0.47f, 0.17f};
inline constexpr glm::vec3 kRock{0.45f, 0.40f, 0.36f};
inline constexpr glm::vec3 kSnow{0.94f, 0.95f, 0.97f};
}  // namespace colours

// classic's bands in metres of height and in steepness (1 - normal.y), from where a colour starts
// to where it is whole.
namespace classicBands {
inline constexpr float kRockFrom = 30.0f, kRockTo = 35.0f;
inline constexpr float kSnowFrom = 50.0f, kSnowTo = 55.0f;
inline constexpr float kCliffSteepFrom = 0.25f, kCliffSteepTo = 0.45f;  // bare rock on steep faces...
inline constexpr float kCliffHeightFrom = 2.0f, kCliffHeightTo = 6.0f;  // ...above the beach
}  // namespace classicBands

namespace continentsColours {
inline constexpr glm::vec3 kWetSand{0.62f, 0.57f, 0.42f};    // below sea level: the coast's fragments stay sand
inline constexpr glm::vec3 kDryGrass{0.55f, 0.54f, 0.29f};
inline constexpr glm::vec3 kForest{0.11f, 0.25f, 0.10f};
inline constexpr glm::vec3 kAlpine{0.42f, 0.44f, 0.30f};     // sparse meadow above the tree line
inline constexpr glm::vec3 kDarkRock{0.34f, 0.32f, 0.30f};
inline constexpr glm::vec3 kScree{0.55f, 0.51f, 0.46f};      // loose stones in the gullies of steep slopes
inline constexpr glm::vec3 kSediment{0.62f, 0.58f, 0.44f};   // gravel and silt on valley floors
}  // namespace continentsColours

// `steepness` is 1 - normal.y (0 flat, 1 vertical).
// The original design's table, whole (water included).
glm::vec3 terrainColour(float height, float steepness);
// Its land without the beach, for the vertices; how much of a fragment is beach (0..1), and the
// sand's colour (wet towards the water line).
glm::vec3 terrainLandColour(float height, float steepness);
float terrainBeach(float height, float steepness);
// terrainLandColour's colours and bands as the classic tile kernel takes them.
classic_kernel::ClassicColourTable classicColourTable();
glm::vec3 terrainSand(float height);

// The continents preset. `moisture` in [0, 1] (Continents::moistureAt): drier ground is
// yellower, has wider beaches and a higher snow line.
glm::vec3 continentsColour(float height, float steepness, float moisture);
// The same split as classic's: land (with the snow) under a beach of up to 2-5 m on gentle ground.
// `crease` is the erosion's (Erosion::colourCrease; 0 where the world is not eroded): bare rock and
// scree in the gullies of steep slopes (crease towards -1), plants on the spurs (towards 1), snow
// lingering in the gullies below the snow line.
// `sediment` (Erosion::colourSediment; 0 likewise) lightens valley floors, less where they are wet.
glm::vec3 continentsLandColour(float height, float steepness, float moisture, float crease = 0.0f, float sediment = 0.0f);
float continentsBeach(float height, float steepness, float moisture);
glm::vec3 continentsSand(float height);
// How much of that colour is snow, 0..1: above a snow line near 2200 m (2000-2400 m with the
// moisture), never on faces steeper than about 40 degrees.
float continentsSnow(float height, float steepness, float moisture, float crease = 0.0f);

}  // namespace sky
