// The flight's touchdowns, told as they happen: a landing or a crash on a runway and its figures
// (a line for the HUD), the run's softest landing, and each runway's softest of every run
// (core/report/landing_records.h), read once and saved after each new record where this run
// keeps saved things (usesSavedSettings).
#pragma once

#include <cstdint>
#include <string>

#include "core/flight/flight_model.h"
#include "core/report/frame_report.h"
#include "core/report/landing_records.h"
#include "core/terrain/terrain.h"
#include "platform/platform.h"

namespace sky {

class LandingLog {
 public:
  // Reads the records kept where `settingsPath` says (nothing when `keep` is false).
  void open(Host& host, const std::string& settingsPath, bool keep);
  // Once a frame after the simulation: the line to say of a touchdown first seen now ("" for none).
  std::string update(const FlightModel& flight, const Terrain& terrain, std::uint32_t seed, Host& host);
  // touchdownAt, bestSinkRate and bestLanding, and landingRecord: the record on r.airfield's runway.
  void report(FrameReport& r, std::uint32_t seed) const;

 private:
  int told_ = 0;                // the flight model's touchdowns told so far
  std::string touchdownAt_;     // the last one's runway ("" off the runways)
  double bestSinkRate_ = -1.0;  // m/s: the run's softest landing (< 0: none yet)
  std::string bestLanding_;     // where it was
  LandingRecords records_;
  bool keep_ = false;
  std::string settingsPath_;
  bool saveFailed_ = false;     // said once
};

}  // namespace sky
