// The flight models: `classic` is the original design's arcade model (thrust against drag at a
// minimum speed, no gravity: core/flight/flight_model.h); `aero` flies under gravity with lift,
// drag and stalls (core/flight/aerodynamics.h).
#pragma once

namespace sky {

enum class FlightPreset { Classic, Aero };

inline constexpr FlightPreset kFlightPresets[] = {FlightPreset::Classic, FlightPreset::Aero};

// The preset's name in flags, URL parameters and the settings file.
inline const char* flightPresetName(FlightPreset p) { return p == FlightPreset::Classic ? "classic" : "aero"; }

}  // namespace sky
