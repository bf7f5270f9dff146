// The app: wires the layers together. Each frame it reads the window's input, advances the
// simulation (core/sim), streams the terrain (core/terrain), draws the scene (render/) and the
// HUD, and reports what it shows. What the HUD asks for is applied between frames.
#pragma once

#include <future>
#include <memory>
#include <string>
#include <vector>

#include "app/hud.h"
#include "core/config/settings.h"
#include "core/input/input_script.h"
#include "core/math/camera.h"
#include "core/report/frame_report.h"
#include "core/report/stats.h"
#include "core/sky/atmosphere.h"
#include "core/sky/sky_cubemap.h"
#include "core/sim/simulation.h"
#include "core/terrain/terrain_pipeline.h"
#include "platform/platform.h"
#include "render/scene_renderer.h"

namespace sky {

class App {
 public:
  // `settings`: this run's (stored settings under the command line); `stored`: what the
  // settings file or browser storage held, which panel edits update and save.
  App(Window& window, Host& host, const Settings& settings, const Settings& stored, std::vector<ScriptEvent> script);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  bool init(std::string& error);
  bool frame();  // false: stop
  void close();  // after the last frame: saves what the HUD changed in it
  int exitCode() const { return exitCode_; }

 private:
  void handleEvents();
  void act(Action action);  // the app's actions, from a person or a script
  void applyHud(const HudActions& actions);
  void newWorld();        // new seed or terrain preset: terrain and the plane's start
  void streamTerrain();   // stream the terrain again (seed, preset, view distance, lost context)
  void applyViewRange();
  void applyTimeOfDay();   // the sky and the lighting (--air scattering: bakes the air's tables)
  void bakeAir(double altitude);       // now, on this thread (what was in flight is dropped)
  void startAirBake(double altitude);  // on a thread of its own, applied kAirBakeFrames later
  void finishAirBake();                // waits for the one in flight, if it is still baking, and applies it
  void saveSettings();
  void watchTerrain();
  void castShadows();
  void onContextLost();
  void onContextRestored();
  FrameReport report() const;

  Window& window_;
  Host& host_;
  TerrainParams terrainParams_;  // the world's tiles and height function (preset: settings_.terrain, set by streamTerrain)
  Settings settings_;
  Settings stored_;      // what the settings file holds
  Settings panelBase_;   // settings_ as of the last save: the panel's edits since differ from it
  std::string saveError_;  // why the last save failed ("" when it worked): the same one is said once
  SceneRenderer scene_;
  std::unique_ptr<TerrainPipeline> terrain_;
  ViewRange range_;
  Simulation sim_;
  Camera camera_;
  HudState hud_;
  HudActions pendingHud_;  // asked during the last frame's HUD, applied before this one
  FrameTimer timer_;
  DrawStats drawStats_;
  ShadowQuality shadowQuality_ = ShadowQuality::Off;  // --shadows, auto resolved for this target
  TreeQuality treeQuality() const;  // --trees, auto resolved for this world and target
  TreeBands treeBands_;             // where the trees are drawn (when they are)
  ShadowSetup shadowSetup_;                           // this frame's cascades
  std::vector<TerrainDrawList> casters_;              // and the terrain each one's light sees
  std::unique_ptr<Atmosphere> atmosphere_;  // made on the first bake (--air scattering)
  CloudCover clouds_;                       // the sky's clouds, the same in every bake
  double airAltitude_ = 0.0, airReach_ = 0.0;  // what the air's tables were baked for, metres
  double airSetupMs_ = 0.0, airBakeMs_ = 0.0;  // the atmosphere's own tables; the last bake (a person's clock)
  long long airBakes_ = 0;
  // A bake for a new altitude band, on a thread of its own where the host has them
  // (HostCapabilities::backgroundBakes): applied a fixed number of frames after it began, so a
  // scripted run stays frame for frame the same however fast the machine is, and the frames
  // between keep the tables of the band before (the air changes little within 10 % of altitude).
  // Declared after the atmosphere and the clouds it reads: destroyed (joined) before them.
  struct AirBake {
    AirTables tables;
    SkyCubemap sky;
    double ms = 0.0;  // the bake's own time, on its thread
  };
  static constexpr long long kAirBakeFrames = 3;
  std::future<AirBake> airInFlight_;
  long long airApplyFrame_ = 0;
  double airInFlightAltitude_ = 0.0, airInFlightReach_ = 0.0;

  double lastTime_ = -1.0;
  bool hidden_ = false, contextLost_ = false;
  bool imgui_ = false;  // ImGui's context and window side exist
  bool screenshotPending_ = false;
  bool firstFrameShown_ = false;
  bool terrainWarm_ = false;  // the first view has loaded
  double worstTerrainMs_ = 0.0;
  long long holeFrames_ = 0;
  long long loadedFrame_ = 0;  // the frame at which the terrain became warm
  long long coveredFrame_ = 0;  // the first frame drawn with no hole in view, at any level
  double coveredSeconds_ = 0.0, startSeconds_ = 0.0;  // a person's clock: since the world began
  void say(std::string message);  // a line in the HUD for a few seconds
  std::string message_;
  double messageUntil_ = 0.0;  // window_.seconds() when the message goes
  int exitCode_ = 0;
};

}  // namespace sky
