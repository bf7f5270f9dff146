// The flight models: `classic` is the original design's arcade model (thrust against drag at a
// minimum speed, no gravity: core/flight/flight_model.h); `aero` flies under gravity with lift,
// drag and stalls (core/flight/aerodynamics.h).
#pragma once

#include "core/config/named.h"

namespace sky {

enum class FlightPreset { Classic, Aero };

// Every preset and its name in flags, URL parameters and the settings file.
inline constexpr Named<FlightPreset> kFlightPresets[] = {{FlightPreset::Classic, "classic"}, {FlightPreset::Aero, "aero"}};
inline const char* flightPresetName(FlightPreset p) { return nameIn(kFlightPresets, p); }

}  // namespace sky
