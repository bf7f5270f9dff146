// Height-banded terrain colours with smooth blends between bands (the original design's table):
// water below 0 m, sand 0-2 m, grass 2-30 m, rock 30-50 m, snow above 50 m. Steep slopes show rock.
#pragma once

#include <glm/vec3.hpp>

namespace sky {

namespace colours {
inline constexpr glm::vec3 kDeepWater{0.04f, 0.16f, 0.32f};
inline constexpr glm::vec3 kShallowWater{0.10f, 0.36f, 0.50f};
inline constexpr glm::vec3 kSand{0.80f, 0.74f, 0.52f};
inline constexpr glm::vec3 kGrass{0.24f, 0.47f, 0.17f};
inline constexpr glm::vec3 kRock{0.45f, 0.40f, 0.36f};
inline constexpr glm::vec3 kSnow{0.94f, 0.95f, 0.97f};
}  // namespace colours

// `steepness` is 1 - normal.y (0 flat, 1 vertical).
glm::vec3 terrainColour(float height, float steepness);

}  // namespace sky
