// The app: wires the layers together. Each frame it reads the window's input, advances the
// simulation (core/sim), streams the terrain (core/terrain), draws the scene (render/) and the
// HUD, and reports what it shows. What the HUD asks for is applied between frames.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/air_baker.h"
#include "app/hud.h"
#include "app/landing_log.h"
#include "app/flight_map.h"
#include "app/settings_keeper.h"
#include "app/shadow_pass.h"
#include "app/start_panel.h"
#include "app/sound.h"
#include "app/streaming_watch.h"
#include "core/config/settings.h"
#include "core/input/input_script.h"
#include "core/math/camera.h"
#include "core/report/frame_report.h"
#include "core/report/heap.h"
#include "core/report/startup_log.h"
#include "core/report/stats.h"
#include "core/sim/simulation.h"
#include "core/terrain/runway_lights.h"
#include "core/terrain/terrain_pipeline.h"
#include "platform/platform.h"
#include "render/scene_renderer.h"

namespace sky {

class App {
 public:
  // `settings`: this run's (stored settings under the command line); `stored`: what the
  // settings file or browser storage held, which panel edits update and save.
  // `replay`: a recording to fly, whose world `settings` are (settingsForReplay).
  App(Window& window, Host& host, const Settings& settings, const StoredSettings& stored, std::vector<ScriptEvent> script,
      std::optional<Recording> replay = std::nullopt);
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
  void saveSettings();  // the panel's changes (SettingsKeeper), and what to say of them
  void onContextLost();
  void onContextRestored();
  FrameReport report() const;
  LandingLog landings_;  // the touchdowns told, the softest landings kept

  void toggleMap() { if (map_.toggle()) window_.setMouseCaptured(false); }  // the pointer picks the airfields
  FlightMap map_;            // N
  std::string startRunway_;  // the runway the flight started lined up on ("" elsewhere)
  StartPanel start_;         // the run's first flight, when no place was asked for
  void applyStart(StartChoice choice);

  Window& window_;
  Host& host_;
  TerrainParams terrainParams_;  // the world's tiles and height function (preset: settings_.terrain, set by streamTerrain)
  Settings settings_;
  SettingsKeeper keeper_;  // saves the panel's changes
  SceneRenderer scene_;
  AppSound sound_;
  std::unique_ptr<TerrainPipeline> terrain_;
  ViewRange range_;
  Simulation sim_;
  Camera camera_;
  HudState hud_;
  HudActions pendingHud_;  // asked during the last frame's HUD, applied before this one
  FrameTimer timer_;
  HeapByMinute heap_;
  DrawStats drawStats_;
  TreeQuality treeQuality() const { return resolvedTrees(settings_, host_.capabilities().autoTrees); }
  TreeBands treeBands_;             // where the trees are drawn (when they are)
  std::vector<Airfield> airfields_;  // near the camera this frame: their runways are painted and lit
  RunwayLights runwayLights_;        // their lights, made again when they change
  ShadowPass shadows_;
  AirBaker air_;  // --air scattering's tables

  double lastTime_ = -1.0;
  bool hidden_ = false, contextLost_ = false;
  std::unique_ptr<HudContext> imgui_;  // once the window is open
  bool screenshotPending_ = false;
  StreamingWatch streaming_;
  StartupLog startup_;  // the run's start, step by step
  void startupStep(const char* name) { startup_.step(name, window_.seconds()); }
  int starting_ = 0;  // the start's steps begun (kStartingSteps)
  // Once for the window and once a frame after: not inlined into both (the page's download).
  [[gnu::noinline]] bool startNext();  // false: it failed, and the host was told (failed)
  bool failed(const std::string& error) { host_.fatal(error); exitCode_ = 1; return false; }
  void say(std::string message) { message_.say(std::move(message), window_.seconds()); }
  HudMessage message_;
  std::optional<Recording> replay_;  // until the start flies it
  int exitCode_ = 0;
};

}  // namespace sky
