#include "core/terrain/terrain_colour.h"

#include <glm/common.hpp>

namespace sky {

namespace {

// classic's bare rock on steep faces above the beach (snow does not hold on cliffs either).
float classicCliff(float h, float steepness) {
  using namespace classicBands;
  return glm::smoothstep(kCliffSteepFrom, kCliffSteepTo, steepness) * glm::smoothstep(kCliffHeightFrom, kCliffHeightTo, h);
}

}  // namespace

glm::vec3 terrainColour(float h, float steepness) {
  using namespace colours;
  using namespace classicBands;
  // Water darkens with depth; each boundary blends over a few metres.
  glm::vec3 c = glm::mix(kDeepWater, kShallowWater, glm::smoothstep(-40.0f, 0.0f, h));
  c = glm::mix(c, kSand, glm::smoothstep(-0.5f, 0.5f, h));
  c = glm::mix(c, kGrass, glm::smoothstep(1.5f, 3.0f, h));
  c = glm::mix(c, kRock, glm::smoothstep(kRockFrom, kRockTo, h));
  c = glm::mix(c, kSnow, glm::smoothstep(kSnowFrom, kSnowTo, h));
  return glm::mix(c, kRock, classicCliff(h, steepness));
}

glm::vec3 terrainLandColour(float h, float steepness) {
  using namespace colours;
  using namespace classicBands;
  glm::vec3 c = glm::mix(kGrass, kRock, glm::smoothstep(kRockFrom, kRockTo, h));
  c = glm::mix(c, kSnow, glm::smoothstep(kSnowFrom, kSnowTo, h));
  return glm::mix(c, kRock, classicCliff(h, steepness));
}

classic_kernel::ClassicColourTable classicColourTable() {
  using namespace colours;
  using namespace classicBands;
  return {{kGrass.r, kGrass.g, kGrass.b}, {kRock.r, kRock.g, kRock.b}, {kSnow.r, kSnow.g, kSnow.b},
          kRockFrom, kRockTo, kSnowFrom, kSnowTo, kCliffSteepFrom, kCliffSteepTo, kCliffHeightFrom, kCliffHeightTo};
}

float terrainBeach(float h, float steepness) {
  return (1.0f - glm::smoothstep(1.5f, 3.0f, h)) * (1.0f - classicCliff(h, steepness));
}

glm::vec3 terrainSand(float h) {
  return glm::mix(colours::kShallowWater, colours::kSand, glm::smoothstep(-0.5f, 0.5f, h));
}

float continentsSnow(float h, float steepness, float moisture, float crease) {
  float snowLine = 2200.0f - 400.0f * (moisture - 0.5f);
  float steepFrom = 0.22f, steepTo = 0.32f;
  if (crease < 0.0f) {
    // Gullies hold their snow: drifts lie in them lower down, and on steeper ground.
    const float gully = glm::smoothstep(0.1f, 0.6f, -crease);
    snowLine -= 250.0f * gully;
    steepFrom += 0.1f * gully;
    steepTo += 0.1f * gully;
  }
  return glm::smoothstep(snowLine, snowLine + 150.0f, h) * (1.0f - glm::smoothstep(steepFrom, steepTo, steepness));
}

glm::vec3 continentsLandColour(float h, float steepness, float moisture, float crease, float sediment) {
  using namespace colours;
  using namespace continentsColours;
  // Vegetation by moisture: dry grass, grass, then forest, which thins out towards the tree line.
  glm::vec3 c = glm::mix(kDryGrass, kGrass, glm::smoothstep(0.2f, 0.5f, moisture));
  const float treeLine = 1500.0f + 300.0f * moisture;
  c = glm::mix(c, kForest, glm::smoothstep(0.5f, 0.8f, moisture) * (1.0f - glm::smoothstep(treeLine - 400.0f, treeLine, h)));
  c = glm::mix(c, kAlpine, glm::smoothstep(treeLine, treeLine + 300.0f, h));
  // Bare rock high up, and on slopes steeper than about 35 degrees (less steep the higher).
  c = glm::mix(c, kRock, glm::smoothstep(1900.0f, 2400.0f, h));
  float rockSlope = 0.17f - 0.06f * glm::smoothstep(1000.0f, 2500.0f, h);
  if (crease > 0.0f) rockSlope += 0.08f * glm::smoothstep(0.1f, 0.6f, crease);  // plants hold on the spurs
  c = glm::mix(c, glm::mix(kRock, kDarkRock, glm::smoothstep(0.3f, 0.5f, steepness)),
               glm::smoothstep(rockSlope, rockSlope + 0.1f, steepness));
  if (crease < 0.0f) {
    // Bare scree in the gullies of slopes steep enough for water to strip them.
    c = glm::mix(c, kScree, glm::smoothstep(0.1f, 0.6f, -crease) * glm::smoothstep(0.04f, 0.12f, steepness));
  }
  if (sediment > 0.0f) c = glm::mix(c, kSediment, sediment * (0.7f - 0.4f * moisture));
  return glm::mix(c, kSnow, continentsSnow(h, steepness, moisture, crease));
}

float continentsBeach(float h, float steepness, float moisture) {
  // Sand up to 2-5 m (wider where dry), on gentle ground.
  const float beachTop = 2.0f + 3.0f * (1.0f - moisture);
  return (1.0f - glm::smoothstep(beachTop - 1.0f, beachTop + 1.0f, h)) * (1.0f - glm::smoothstep(0.1f, 0.25f, steepness));
}

glm::vec3 continentsSand(float h) {
  return glm::mix(continentsColours::kWetSand, colours::kSand, glm::smoothstep(-1.0f, 0.5f, h));
}

glm::vec3 continentsColour(float h, float steepness, float moisture) {
  return glm::mix(continentsLandColour(h, steepness, moisture), continentsSand(h), continentsBeach(h, steepness, moisture));
}

}  // namespace sky
