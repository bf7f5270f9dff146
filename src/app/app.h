// The app: owns the world (terrain, plane, camera), reads input, steps the simulation at a
// fixed rate, draws the scene and the HUD, and writes the outputs tests read.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/controls.h"
#include "app/hud.h"
#include "app/world_terrain.h"
#include "core/math/camera.h"
#include "core/flight/chase_camera.h"
#include "core/flight/fixed_step.h"
#include "core/flight/flight_model.h"
#include "core/input/input_script.h"
#include "core/config/settings.h"
#include "core/report/stats.h"
#include "platform/platform.h"
#include "render/aircraft_renderer.h"
#include "render/lighting.h"
#include "render/sky_renderer.h"
#include "render/terrain_renderer.h"

namespace sky {

class App {
 public:
  // `settings`: this run's (stored settings under the command line); `stored`: what the
  // settings file or browser storage held, which panel edits update and save.
  App(Platform& platform, const Settings& settings, const Settings& stored, std::vector<ScriptEvent> script);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  bool init(std::string& error);
  bool frame();  // false: stop
  int exitCode() const { return exitCode_; }
  std::string statsJson() const;

 private:
  void handleEvents();
  void keyDown(Key key);
  void trackTerrain();
  void respawn();
  void snapToPlane();
  void simulate(double dt);
  void updateCamera(double dt);
  void render();
  void finish();
  void applyTimeOfDay();
  void saveSettings(const std::string& before);
  std::string startScript(const std::string& text);  // "" or the parse error
  void applyViewDistance();
  void regenerate();     // new world (seed): terrain and the plane's start
  void rebuildTerrain();  // stream the terrain again (seed, view distance, lost context)
  bool initGpu(std::string& error);
  void onContextLost();
  void onContextRestored();
  GroundQuery ground() const;
  HudView hudView() const;

  Platform& platform_;
  Settings settings_;
  Settings stored_;
  TerrainRenderer terrainRenderer_;
  SkyRenderer skyRenderer_;
  AircraftRenderer aircraftRenderer_;
  std::unique_ptr<WorldTerrain> world_;
  FlightModel flight_;
  FlightState previousState_;
  FixedStepper stepper_;
  ChaseCamera chase_;
  Camera camera_;
  Controls controls_;
  HudState hud_;
  Lighting lighting_;
  FrameTimer timer_;
  std::optional<ScriptPlayer> script_;
  FlightInput scriptedAxes_;

  double lastTime_ = -1.0;
  double simTime_ = 0.0;
  bool paused_ = false, hidden_ = false, contextLost_ = false;
  bool imgui_ = false, hudRenderer_ = false;  // ImGui's context + window side; its GL side
  long long simSteps_ = 0;
  bool terrainWarm_ = false;
  bool screenshotPending_ = false;
  double worstTerrainMs_ = 0.0;
  long long holeFrames_ = 0;
  bool firstFrameShown_ = false;
  DrawStats drawStats_;
  std::string message_;
  std::string renderer_;  // the GL driver's name, read once per context
  int exitCode_ = 0;
};

}  // namespace sky
