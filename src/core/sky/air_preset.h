// How the air looks (--air): `scattering` is the physically based sky and aerial perspective
// (core/sky/atmosphere.h, air_tables.h); `fog` is the original design's linear fog towards a
// gradient sky (sky_model.h, sky_cubemap.h), kept as it was.
#pragma once

namespace sky {

enum class AirPreset { Scattering, Fog };

inline constexpr AirPreset kAirPresets[] = {AirPreset::Scattering, AirPreset::Fog};

// The preset's name in flags, URL parameters and the settings file.
inline const char* airPresetName(AirPreset p) { return p == AirPreset::Scattering ? "scattering" : "fog"; }

}  // namespace sky
