// The terrain presets: which height function and colours a world has. `classic` is the original
// design's (FBM of Perlin noise, 150 m hills, height bands) kept bit for bit; `continents`
// (core/terrain/continents.h) is the world for the far view: continents, ranges, plains.
#pragma once

#include "core/config/named.h"

namespace sky {

enum class TerrainPreset { Classic, Continents };

// Every preset and its name in flags, URL parameters and the settings file.
inline constexpr Named<TerrainPreset> kTerrainPresets[] = {{TerrainPreset::Classic, "classic"},
                                                           {TerrainPreset::Continents, "continents"}};
inline const char* terrainPresetName(TerrainPreset p) { return nameIn(kTerrainPresets, p); }

}  // namespace sky
