// The terrain presets: which height function and colours a world has. `classic` is the original
// design's (FBM of Perlin noise, 150 m hills, height bands) kept bit for bit; `continents`
// (core/terrain/continents.h) is the world for the far view: continents, ranges, plains.
#pragma once

namespace sky {

enum class TerrainPreset { Classic, Continents };

inline constexpr TerrainPreset kTerrainPresets[] = {TerrainPreset::Classic, TerrainPreset::Continents};

// The preset's name in flags, URL parameters and the settings file.
inline const char* terrainPresetName(TerrainPreset p) { return p == TerrainPreset::Classic ? "classic" : "continents"; }

}  // namespace sky
