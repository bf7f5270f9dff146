// How the air looks (--air): `scattering` is the physically based sky and aerial perspective
// (core/sky/atmosphere.h, air_tables.h); `fog` is the original design's linear fog towards a
// gradient sky (sky_model.h, sky_cubemap.h), kept as it was.
#pragma once

#include "core/config/named.h"

namespace sky {

enum class AirPreset { Scattering, Fog };

// Every preset and its name in flags, URL parameters and the settings file.
inline constexpr Named<AirPreset> kAirPresets[] = {{AirPreset::Scattering, "scattering"}, {AirPreset::Fog, "fog"}};
inline const char* airPresetName(AirPreset p) { return nameIn(kAirPresets, p); }

}  // namespace sky
