// The scattering air's tables (--air scattering: core/sky/air_tables.h) for the eye: baked now
// at the start, on a new time of day or view distance, and again once the eye has left its
// altitude band. A band's bake runs on a thread of its own where the host has them
// (HostCapabilities::backgroundBakes), and is applied a fixed number of frames after it began,
// so a scripted run stays frame for frame the same however fast the machine is; the frames
// between keep the tables of the band before (the air changes little within 10 % of altitude).
#pragma once

#include <array>
#include <future>
#include <memory>

#include <glm/vec3.hpp>

#include "core/config/settings.h"
#include "core/report/frame_report.h"
#include "core/sky/air_tables.h"
#include "core/sky/atmosphere.h"
#include "core/sky/night.h"
#include "core/sky/sky_cubemap.h"
#include "render/scene_renderer.h"

namespace sky {

class AirBaker {
 public:
  explicit AirBaker(bool background) : background_(background) {}
  ~AirBaker();  // joins a bake in flight
  AirBaker(const AirBaker&) = delete;
  AirBaker& operator=(const AirBaker&) = delete;

  // The run's first bake, begun before the scene exists where the host has threads for bakes:
  // the atmosphere's own tables, the clouds and the first tables for the settings' time, on a
  // thread of their own while the world and the scene are made, applied by the first update()
  // (before the first frame is drawn, waiting for it if need be). Elsewhere, or with --air fog,
  // nothing: setTime() bakes them then.
  void start(const Settings& settings, double eyeAltitude, double reach);
  // Now, on this thread, for the sun's direction, the eye's altitude and the far plane's
  // distance (metres); a bake in flight is dropped.
  void bake(SceneRenderer& scene, const glm::vec3& sun, double altitude, double reach);
  // Once a frame (`frame`: the frames drawn so far): applies the bake in flight once its frame
  // has come, and starts one when the eye has left the band of the tables in use.
  void update(SceneRenderer& scene, long long frame, const glm::vec3& sun, double eyeAltitude, double reach);

  // The sky and the light for the settings' time of day and moon age: the night's moon (which
  // also lights the clouds of the bakes from now on), and the fog's sky (--air fog) or the
  // scattering air's tables baked now for the eye's altitude and the far plane's distance.
  void setTime(SceneRenderer& scene, const Settings& settings, double eyeAltitude, double reach);
  // A new far plane: the aerial perspective reaches it, so tables baked (or baking) for another
  // are baked again.
  void setReach(SceneRenderer& scene, const Settings& settings, double reach);

  bool baked() const { return atmosphere_ != nullptr || inFlight_.valid(); }  // or baking
  double altitude() const { return altitude_; }  // what the tables in use were baked for
  double reach() const { return reach_; }
  double setupMs() const { return setupMs_; }  // the atmosphere's own tables and the clouds, once
  double bakeMs() const { return bakeMs_; }    // the last bake (a person's clock)
  long long bakes() const { return bakes_; }
  void report(FrameReport& r) const;  // the bakes' figures

 private:
  struct Bake {
    AirTables tables;
    SkyCubemap sky;
    double ms = 0.0;  // the bake's own time, on its thread
    std::unique_ptr<Atmosphere> atmosphere;  // the first bake's (start()), with the clouds
    CloudCover clouds;
    double setupMs = 0.0;
  };
  Bake takeInFlight();  // joins the bake in flight; the first one's atmosphere is kept
  // On any thread: the atmosphere's own tables and the clouds, once (atmosphere, clouds,
  // setupMs); the tables and the sky cube map for one eye (tables, sky, ms).
  static void setUp(Bake& b);
  static void bakeInto(Bake& b, const Atmosphere& air, const CloudCover& clouds, const glm::vec3& sun, double altitude,
                       double reach, const Moon& moon);
  void adopt(Bake& b);  // a first bake's atmosphere and clouds, kept for the bakes after it
  void apply(SceneRenderer& scene, Bake& b, double altitude, double reach);  // the tables in use from now on
  static constexpr long long kApplyAfterFrames = 3;

  bool background_;
  std::unique_ptr<Atmosphere> atmosphere_;  // made on the first bake
  CloudCover clouds_;                       // the sky's clouds, the same in every bake
  Moon moon_;
  double altitude_ = 0.0, reach_ = 0.0;
  double setupMs_ = 0.0, bakeMs_ = 0.0;
  long long bakes_ = 0;
  // Declared after the atmosphere and the clouds it reads: joined (in the destructor) first.
  std::future<Bake> inFlight_;
  long long applyFrame_ = 0;
  double inFlightAltitude_ = 0.0, inFlightReach_ = 0.0;
  std::array<double, 3> startedFor_{};  // start()'s time of day, moon age and reach
};

}  // namespace sky
