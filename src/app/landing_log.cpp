#include "app/landing_log.h"

#include <cstdio>
#include <vector>

#include "core/math/units.h"

namespace sky {
namespace {

// The airfield whose runway's centre is `centre`, named ("" for none).
std::string runwayAt(const Terrain& terrain, std::uint32_t seed, const glm::dvec2& centre) {
  std::vector<Airfield> fields;
  terrain.airfieldsNear(centre.x, centre.y, centre.x, centre.y, fields);
  for (const Airfield& f : fields) {
    if (f.centre == centre) return runwayLabel(seed, f);
  }
  return "";
}

}  // namespace

void LandingLog::open(Host& host, const std::string& settingsPath, bool keep) {
  keep_ = keep;
  settingsPath_ = settingsPath;
  if (keep_) records_ = LandingRecords::parse(host.loadLandings(settingsPath_));
}

std::string LandingLog::update(const FlightModel& flight, const Terrain& terrain, std::uint32_t seed, Host& host) {
  const FlightState& s = flight.state();
  const Touchdown& t = s.touchdown;
  if (s.touchdowns < told_) {  // a new flight (a new world, a start elsewhere): nothing told yet
    told_ = 0;
    touchdownAt_.clear();
  }
  if (s.touchdowns == told_) return "";
  told_ = s.touchdowns;
  touchdownAt_ = t.onRunway ? runwayAt(terrain, seed, t.runway) : "";
  if (!t.onRunway) return "";  // a crash off the runways: the HUD says so
  char figures[160];
  std::snprintf(figures, sizeof figures, "%.1f m/s, %.1f degrees, centreline %.0f m", t.sinkRate, t.bank * kDegreesPerRadian,
                t.centreline);
  const std::string& where = touchdownAt_;
  if (!t.landed) {
    const FlightParams& p = flight.params();
    const char* why = t.sinkRate > p.maxSinkRate          ? "too hard"
                      : t.bank > p.maxTouchdownBank        ? "banked"
                      : t.pitch < p.minTouchdownPitch      ? "nose first"
                      : t.pitch > p.maxTouchdownPitch      ? "tail first"
                                                           : "too fast";
    return "Crashed landing at " + where + " (" + why + "): " + figures;
  }
  if (bestSinkRate_ < 0.0 || t.sinkRate < bestSinkRate_) {
    bestSinkRate_ = t.sinkRate;
    bestLanding_ = where;
  }
  const double before = records_.best(seed, where);
  if (!records_.add(seed, where, t.sinkRate)) return "Landed at " + where + ": " + figures;
  std::string error;
  if (keep_ && !host.storeLandings(settingsPath_, records_.text(), error) && !saveFailed_) {
    saveFailed_ = true;
    host.warn("landings not kept: " + error);
  }
  return "Landed at " + where + ": " + figures + (before < 0.0 ? " - the first here" : " - your softest here");
}

void LandingLog::report(FrameReport& r, std::uint32_t seed) const {
  r.touchdownAt = touchdownAt_;
  r.bestSinkRate = bestSinkRate_;
  r.bestLanding = bestLanding_;
  r.landingRecord = r.airfield.empty() ? -1.0 : records_.best(seed, r.airfield);
}

}  // namespace sky
