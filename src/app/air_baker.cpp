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

void AirBaker::setUp(Bake& b) {
  const auto start = std::chrono::steady_clock::now();
  b.atmosphere = std::make_unique<Atmosphere>();
  b.clouds = bakeCloudCover(128);
  b.setupMs = millisecondsSince(start);
}

void AirBaker::bakeInto(Bake& b, const Atmosphere& air, const CloudCover& clouds, const glm::vec3& sun, double altitude,
                        double reach, const Moon& moon) {
  const auto start = std::chrono::steady_clock::now();
  b.tables = bakeAirTables(air, sun, altitude, reach);
  b.sky = skyOf(b.tables, air, &clouds, moon);
  b.ms = millisecondsSince(start);
}

void AirBaker::adopt(Bake& b) {
  if (!b.atmosphere) return;
  atmosphere_ = std::move(b.atmosphere);
  clouds_ = std::move(b.clouds);
  setupMs_ = b.setupMs;
}

void AirBaker::apply(SceneRenderer& scene, Bake& b, double altitude, double reach) {
  scene.setAir(b.tables, std::move(b.sky));
  bakeMs_ = b.ms;
  altitude_ = altitude;
  reach_ = reach;
  ++bakes_;
}

void AirBaker::start(const Settings& settings, double eyeAltitude, double reach) {
  if (!background_ || settings.air != AirPreset::Scattering || atmosphere_ || inFlight_.valid()) return;
  moon_ = moonAt(settings.timeOfDay, settings.moonAge);
  inFlight_ = std::async(std::launch::async, [sun = skyAt(settings.timeOfDay).sunDirection, eyeAltitude, reach, moon = moon_] {
    Bake b;
    setUp(b);
    bakeInto(b, *b.atmosphere, b.clouds, sun, eyeAltitude, reach, moon);
    return b;
  });
  applyFrame_ = 0;  // the first update, before the first frame is drawn
  startedFor_ = {settings.timeOfDay, settings.moonAge, reach};
  inFlightAltitude_ = eyeAltitude;
  inFlightReach_ = reach;
}

AirBaker::Bake AirBaker::takeInFlight() {
  Bake b = inFlight_.get();  // waits if it is still baking
  adopt(b);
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
  Bake b;
  if (!atmosphere_) {
    setUp(b);
    adopt(b);
  }
  bakeInto(b, *atmosphere_, clouds_, sun, altitude, reach, moon_);
  apply(scene, b, altitude, reach);
}

void AirBaker::update(SceneRenderer& scene, long long frame, const glm::vec3& sun, double eyeAltitude, double reach) {
  if (inFlight_.valid() && frame >= applyFrame_) {
    Bake done = takeInFlight();
    apply(scene, done, inFlightAltitude_, inFlightReach_);
  }
  if (inFlight_.valid() || std::fabs(eyeAltitude - altitude_) <= band(altitude_)) return;
  if (!atmosphere_ || !background_) {
    bake(scene, sun, eyeAltitude, reach);
    return;
  }
  const Atmosphere* air = atmosphere_.get();
  const CloudCover* clouds = &clouds_;
  inFlight_ = std::async(std::launch::async, [air, clouds, sun, eyeAltitude, reach, moon = moon_] {
    Bake b;
    bakeInto(b, *air, *clouds, sun, eyeAltitude, reach, moon);
    return b;
  });
  applyFrame_ = frame + kApplyAfterFrames;
  inFlightAltitude_ = eyeAltitude;
  inFlightReach_ = reach;
}

}  // namespace sky
