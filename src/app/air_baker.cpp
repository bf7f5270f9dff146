#include "app/air_baker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "core/sky/sky_model.h"

namespace sky {

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The tables are baked again once the eye has left this band around their altitude (metres).
double band(double altitude) { return std::max(150.0, 0.1 * altitude); }

// The sky cube map of `tables`, its clouds lit by the light that leads (the moon at night).
SkyCubemap skyOf(const AirTables& tables, const Atmosphere& air, const CloudCover* clouds, const Moon& moon) {
  const SkyState lit = cloudLight(tables.state, moon);
  return bakeAirCubemap(tables, air, clouds, 128, kDefaultCloudOpacity, &lit);
}

}  // namespace

void AirBaker::report(FrameReport& r) const {
  r.airSetupMs = setupMs_;
  r.airBakeMs = bakeMs_;
  r.airBakes = bakes_;
  r.airAltitude = altitude_;
}

AirBaker::~AirBaker() {
  if (inFlight_.valid()) inFlight_.wait();
}

void AirBaker::start(const Settings& settings, double eyeAltitude, double reach) {
  if (!background_ || settings.air != AirPreset::Scattering || atmosphere_ || inFlight_.valid()) return;
  moon_ = moonAt(settings.timeOfDay, settings.moonAge);
  inFlight_ = std::async(std::launch::async, [sun = skyAt(settings.timeOfDay).sunDirection, eyeAltitude, reach, moon = moon_] {
    auto start = std::chrono::steady_clock::now();
    Bake b;
    b.atmosphere = std::make_unique<Atmosphere>();
    b.clouds = bakeCloudCover(128);
    b.setupMs = millisecondsSince(start);
    start = std::chrono::steady_clock::now();
    b.tables = bakeAirTables(*b.atmosphere, sun, eyeAltitude, reach);
    b.sky = skyOf(b.tables, *b.atmosphere, &b.clouds, moon);
    b.ms = millisecondsSince(start);
    return b;
  });
  applyFrame_ = 0;  // the first update, before the first frame is drawn
  startedFor_ = {settings.timeOfDay, settings.moonAge, reach};
  inFlightAltitude_ = eyeAltitude;
  inFlightReach_ = reach;
}

AirBaker::Bake AirBaker::takeInFlight() {
  Bake b = inFlight_.get();  // waits if it is still baking
  if (b.atmosphere) {
    atmosphere_ = std::move(b.atmosphere);
    clouds_ = std::move(b.clouds);
    setupMs_ = b.setupMs;
  }
  return b;
}

void AirBaker::setTime(SceneRenderer& scene, const Settings& settings, double eyeAltitude, double reach) {
  moon_ = moonAt(settings.timeOfDay, settings.moonAge);
  scene.setNight(moon_, settings.timeOfDay);
  if (settings.air == AirPreset::Fog) {
    scene.setSky(skyAt(settings.timeOfDay));
    return;
  }
  if (inFlight_.valid() && !atmosphere_ && startedFor_ == std::array<double, 3>{settings.timeOfDay, settings.moonAge, reach}) {
    return;  // start()'s first bake is for this very time: update() applies it
  }
  bake(scene, skyAt(settings.timeOfDay).sunDirection, eyeAltitude, reach);
}

void AirBaker::setReach(SceneRenderer& scene, const Settings& settings, double reach) {
  if (settings.air == AirPreset::Scattering && baked() && reach != (inFlight_.valid() ? inFlightReach_ : reach_)) {
    bake(scene, skyAt(settings.timeOfDay).sunDirection, altitude_, reach);
  }
}

void AirBaker::bake(SceneRenderer& scene, const glm::vec3& sun, double altitude, double reach) {
  if (inFlight_.valid()) takeInFlight();  // superseded by this one
  if (!atmosphere_) {
    const auto start = std::chrono::steady_clock::now();
    atmosphere_ = std::make_unique<Atmosphere>();
    clouds_ = bakeCloudCover(128);
    setupMs_ = millisecondsSince(start);
  }
  const auto start = std::chrono::steady_clock::now();
  const AirTables tables = bakeAirTables(*atmosphere_, sun, altitude, reach);
  scene.setAir(tables, skyOf(tables, *atmosphere_, &clouds_, moon_));
  bakeMs_ = millisecondsSince(start);
  altitude_ = altitude;
  reach_ = reach;
  ++bakes_;
}

void AirBaker::update(SceneRenderer& scene, long long frame, const glm::vec3& sun, double eyeAltitude, double reach) {
  if (inFlight_.valid() && frame >= applyFrame_) {
    Bake done = takeInFlight();
    scene.setAir(done.tables, std::move(done.sky));
    bakeMs_ = done.ms;
    altitude_ = inFlightAltitude_;
    reach_ = inFlightReach_;
    ++bakes_;
  }
  if (inFlight_.valid() || std::fabs(eyeAltitude - altitude_) <= band(altitude_)) return;
  if (!atmosphere_ || !background_) {
    bake(scene, sun, eyeAltitude, reach);
    return;
  }
  const Atmosphere* air = atmosphere_.get();
  const CloudCover* clouds = &clouds_;
  inFlight_ = std::async(std::launch::async, [air, clouds, sun, eyeAltitude, reach, moon = moon_] {
    const auto start = std::chrono::steady_clock::now();
    Bake b;
    b.tables = bakeAirTables(*air, sun, eyeAltitude, reach);
    b.sky = skyOf(b.tables, *air, clouds, moon);
    b.ms = millisecondsSince(start);
    return b;
  });
  applyFrame_ = frame + kApplyAfterFrames;
  inFlightAltitude_ = eyeAltitude;
  inFlightReach_ = reach;
}

}  // namespace sky
