#include "app/app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <utility>

#include <imgui.h>

#include "app/outputs.h"
#include "core/sky/air_tables.h"
#include "core/terrain/forest.h"
#include "core/sky/sky_model.h"
#include "core/math/units.h"

namespace sky {

namespace {


double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The air's tables are baked for the eye's altitude; they are baked again once it has left
// this band around it (metres).
double airBand(double altitude) { return std::max(150.0, 0.1 * altitude); }

}  // namespace

App::App(Window& window, Host& host, const Settings& settings, const Settings& stored, std::vector<ScriptEvent> script)
    : window_(window), host_(host), settings_(settings), stored_(stored), panelBase_(settings) {
  sim_.setPaused(settings.startPaused);
  if (!script.empty()) sim_.playScript(std::move(script));
}

App::~App() {
  scene_.release();
  if (imgui_) {
    window_.imguiShutdown();
    ImGui::DestroyContext();
  }
}

bool App::init(std::string& error) {
  WindowConfig config;
  config.width = settings_.width;
  config.height = settings_.height;
  config.msaa = settings_.msaa;
  if (!window_.open(config, error)) return false;

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the HUD's layout is fixed; no imgui.ini beside the binary
  ImGui::StyleColorsDark();
  window_.imguiInit();
  imgui_ = true;
  hud_.wireframeAvailable = SceneRenderer::wireframeSupported();
  hud_.touchScreen = host_.capabilities().touchScreen;
  hud_.topRightInset = host_.capabilities().topRightInset;

  newWorld();
  if (!scene_.init(terrainParams_, settings_.shaderDir, error)) return false;
  applyViewRange();  // the fog, now that the scene exists
  applyTimeOfDay();
  if (host_.capabilities().runtimeScripts) {
    host_.setScriptHandler([this](const std::string& text) { return sim_.playScript(text); });
  }
  lastTime_ = window_.seconds();
  return true;
}

void App::onContextLost() {
  // Let go of every GL object now, while the lost context ignores the calls: after the
  // restore nothing refers to the old context's objects.
  contextLost_ = true;
  sim_.releasePerson();
  scene_.release();
}

void App::onContextRestored() {
  // Rebuild every GL object, and stream the terrain again around where the plane is now
  // (the flight itself goes on where it was).
  std::string error;
  if (!scene_.init(terrainParams_, settings_.shaderDir, error)) {
    host_.fatal("after the graphics context came back: " + error);
    return;
  }
  streamTerrain();
  contextLost_ = false;
  lastTime_ = window_.seconds();
}

void App::streamTerrain() {
  applyViewRange();
  terrain_.reset();  // joins the old workers before the new terrain starts
  terrainParams_.preset = settings_.terrain;
  terrainParams_.erosion = settings_.erosion;
  terrainParams_.trees = treeQuality() != TreeQuality::Off;
  terrain_ = std::make_unique<TerrainPipeline>(settings_.seed, range_, host_.workerThreads(), terrainParams_);
  sim_.setGround([t = terrain_->sharedTerrain()](double x, double z) { return t->heightAt(x, z); });
  ObstacleQuery trees;  // the tiles' trees, from the height function: the plane crashes into them
  if (terrainParams_.trees) {
    trees.hit = [f = std::make_shared<const Forest>(terrain_->sharedTerrain())](const glm::dvec3& p, double margin) {
      return f->hit(p, margin);
    };
    trees.reach = forest::kTallest;
  }
  sim_.setObstacles(std::move(trees));
  terrainWarm_ = false;
  loadedFrame_ = 0;
  coveredFrame_ = 0;
  startSeconds_ = window_.seconds();
}

void App::newWorld() {
  streamTerrain();
  // Without --pos: above the origin (in the continents, the nearest land to it, since the origin
  // may be sea; classic keeps the original design's start), lifted clear of the terrain there
  // and ahead.
  glm::dvec3 start(0.0);
  if (settings_.terrain == TerrainPreset::Continents) {
    const double heading = settings_.headingDegrees / kDegreesPerRadian;
    const glm::dvec2 facing(std::cos(heading), std::sin(heading));
    start = landNear(terrain_->terrain(), 0.0, 0.0, 30.0, 600.0, 500.0, 100000.0, facing) * glm::dvec3(1, 0, 1);
  }
  sim_.setFlightModel(settings_.flight, settings_.assist);
  sim_.start(settings_.startPosition.value_or(start), settings_.headingDegrees / kDegreesPerRadian, !settings_.startPosition);
}

void App::applyViewRange() {
  range_ = viewRangeFor(terrainParams_, settings_.viewDistance, settings_.fogStart, settings_.fogEnd, settings_.lod);
  scene_.setFog(range_);
  camera_.farPlane = static_cast<float>(range_.farPlane);
  // The aerial perspective reaches the far plane: a new view distance needs new tables.
  if (settings_.air == AirPreset::Scattering && atmosphere_ && range_.farPlane != airReach_) bakeAir(airAltitude_);
}

void App::applyTimeOfDay() {
  if (settings_.air == AirPreset::Fog) {
    scene_.setSky(skyAt(settings_.timeOfDay));
    return;
  }
  bakeAir(sim_.chase().position().y);
}

void App::bakeAir(double altitude) {
  if (airInFlight_.valid()) airInFlight_.get();  // superseded by this one
  if (!atmosphere_) {
    const auto start = std::chrono::steady_clock::now();
    atmosphere_ = std::make_unique<Atmosphere>();
    clouds_ = bakeCloudCover(128);
    airSetupMs_ = millisecondsSince(start);
  }
  const auto start = std::chrono::steady_clock::now();
  const AirTables tables = bakeAirTables(*atmosphere_, skyAt(settings_.timeOfDay).sunDirection, altitude, range_.farPlane);
  scene_.setAir(tables, bakeAirCubemap(tables, *atmosphere_, &clouds_));
  airBakeMs_ = millisecondsSince(start);
  airAltitude_ = altitude;
  airReach_ = range_.farPlane;
  ++airBakes_;
}

void App::startAirBake(double altitude) {
  if (!atmosphere_ || !host_.capabilities().backgroundBakes) {
    bakeAir(altitude);
    return;
  }
  const Atmosphere* air = atmosphere_.get();
  const CloudCover* clouds = &clouds_;
  const glm::vec3 sun = skyAt(settings_.timeOfDay).sunDirection;
  const double reach = range_.farPlane;
  airInFlight_ = std::async(std::launch::async, [air, clouds, sun, altitude, reach] {
    const auto start = std::chrono::steady_clock::now();
    AirBake bake;
    bake.tables = bakeAirTables(*air, sun, altitude, reach);
    bake.sky = bakeAirCubemap(bake.tables, *air, clouds);
    bake.ms = millisecondsSince(start);
    return bake;
  });
  airApplyFrame_ = timer_.frames() + kAirBakeFrames;
  airInFlightAltitude_ = altitude;
  airInFlightReach_ = reach;
}

void App::finishAirBake() {
  AirBake bake = airInFlight_.get();
  scene_.setAir(bake.tables, std::move(bake.sky));
  airBakeMs_ = bake.ms;
  airAltitude_ = airInFlightAltitude_;
  airReach_ = airInFlightReach_;
  ++airBakes_;
}

// Saves what the person changed in the panel since the last save, on top of what was stored:
// values that came from the command line or a shared link stay this run's.
void App::saveSettings() {
  if (!usesSavedSettings(settings_)) return;  // automation runs leave no trace
  stored_ = withChangedSettings(panelBase_, settings_, stored_);
  panelBase_ = settings_;
  std::string error;
  if (host_.storeSettings(settings_.settingsPath, serializeSettings(stored_), error)) {
    if (message_.rfind("Settings not saved", 0) == 0) message_.clear();
  } else if (error != saveError_) {  // a file that is no file fails every save alike: said once
    host_.warn("settings not saved (kept for this run): " + error);
    say("Settings not saved: " + error);
  }
  saveError_ = error;
}

void App::applyHud(const HudActions& actions) {
  settings_ = clampSettings(settings_);  // typed values obey the flags' limits
  if (actions.settingsChanged) saveSettings();
  sim_.setFlightModel(settings_.flight, settings_.assist);  // from the panel; nothing when unchanged
  if (actions.regenerate || settings_.terrain != terrainParams_.preset || settings_.erosion != terrainParams_.erosion) {
    newWorld();
  } else if (actions.viewChanged || (treeQuality() != TreeQuality::Off) != terrainParams_.trees) {
    streamTerrain();
  } else if (actions.fogChanged) {
    applyViewRange();
  }
  if (actions.timeChanged) applyTimeOfDay();
}

TreeQuality App::treeQuality() const {
  if (settings_.trees != TreeQuality::Auto) return settings_.trees;
  return settings_.terrain == TerrainPreset::Classic ? TreeQuality::Off : host_.capabilities().autoTrees;
}

// This frame's shadow cascades for the camera and the sun, and the terrain each one's light sees.
void App::castShadows() {
  shadowQuality_ = settings_.shadows == ShadowQuality::Auto ? host_.capabilities().autoShadows : settings_.shadows;
  const glm::dvec3 sun(skyAt(settings_.timeOfDay).sunDirection);
  const double casterTop = std::max(kHighestGround, camera_.position.y + 50.0);  // the plane too, however high
  shadowSetup_ = shadowCascades(camera_, sun, shadowConfig(shadowQuality_), casterTop);
  casters_.clear();
  for (const ShadowCascade& c : shadowSetup_.cascades) casters_.push_back(terrain_->drawList(camera_, c.casters));
}

// Evidence that streaming keeps up: once the first view has loaded, the worst main-thread
// time spent on terrain in a frame, and the frames with a hole on the ground track ahead
// (up to where the fog has nearly hidden the terrain).
void App::watchTerrain() {
  if (!terrainWarm_) {
    terrainWarm_ = terrain_->pendingTiles() == 0;
    if (terrainWarm_) loadedFrame_ = timer_.frames() + 1;  // this frame, drawn with every wanted tile
    return;
  }
  worstTerrainMs_ = std::max(worstTerrainMs_, terrain_->lastUpdateMs());
  const FlightState& s = sim_.flight().state();
  holeFrames_ += terrain_->missingAhead(s.position, s.front(), range_.fogEnd * 0.8) > 0;
}

void App::act(Action action) {
  switch (action) {
    case Action::Help: hud_.showHelp = !hud_.showHelp; break;
    case Action::CycleHud:  // from what is shown (auto means one or the other), and kept
      if (!settings_.hud) break;  // --hud off: nothing is shown to cycle
      settings_.hudLayout = nextHudLayout(hud_.shown);
      saveSettings();
      break;
    case Action::ReleaseMouse: window_.setMouseCaptured(false); break;
    case Action::Screenshot: screenshotPending_ = true; break;  // taken after this frame is drawn
    default: break;
  }
}

void App::handleEvents() {
  const bool imguiKeyboard = ImGui::GetIO().WantCaptureKeyboard;
  const bool imguiMouse = ImGui::GetIO().WantCaptureMouse;
  for (const InputEvent& e : window_.pollEvents()) {
    switch (e.type) {
      case InputEvent::Type::KeyDown:
        if (imguiKeyboard && !window_.mouseCaptured()) break;
        act(sim_.press(e.key, InputSource::Person));
        break;
      case InputEvent::Type::KeyUp: sim_.release(e.key, InputSource::Person); break;
      case InputEvent::Type::MouseButtonDown:
        if (e.button == 0 && !imguiMouse && !window_.mouseCaptured()) window_.setMouseCaptured(true);
        break;
      case InputEvent::Type::FocusLost: sim_.releasePerson(); break;
      case InputEvent::Type::Hidden:
        hidden_ = true;
        sim_.releasePerson();
        break;
      case InputEvent::Type::Visible:
        hidden_ = false;
        lastTime_ = window_.seconds();  // no time jump on return
        break;
      case InputEvent::Type::ContextLost: onContextLost(); break;  // no GL calls until it is back
      case InputEvent::Type::ContextRestored: onContextRestored(); break;
    }
  }
}

void App::say(std::string message) {
  message_ = std::move(message);
  messageUntil_ = window_.seconds() + 6.0;  // long enough to read a path; a person's clock, not the simulation's
}

void App::close() {
  if (std::exchange(pendingHud_, HudActions{}).settingsChanged) saveSettings();  // an edit in the last frame
}

FrameReport App::report() const {
  FrameReport r;
  const FlightState& s = sim_.flight().state();
  const glm::ivec2 fb = window_.framebufferSize();
  r.frames = timer_.frames();
  r.meanFrameMs = timer_.meanMs();
  r.worstFrameMs = timer_.worstMs();
  r.lastFrameMs = timer_.lastMs();
  r.recent = timer_.recent();
  r.frameHistoryMs = timer_.historyMs();
  r.renderer = scene_.driverName();
  r.width = fb.x;
  r.height = fb.y;
  r.seed = settings_.seed;
  r.terrain = terrainPresetName(terrainParams_.preset);
  r.flight = flightPresetName(sim_.flight().params().model);
  r.hudLayout = settings_.hud ? hudLayoutName(hud_.shown) : "hidden";
  r.hudRect.assign(std::begin(hud_.rect), std::end(hud_.rect));
  r.touchScreen = hud_.touchScreen;
  if (sim_.flight().params().model == FlightPreset::Aero) {
    r.angleOfAttackDeg = s.angleOfAttack * kDegreesPerRadian;
    r.stalled = s.stalled && !s.crashed;
    r.stallWarning = s.stallWarning && !s.crashed;
  }
  r.timeOfDay = settings_.timeOfDay;
  r.simTime = sim_.time();
  r.position = s.position;
  r.speed = s.speed;
  r.headingDeg = s.headingDegrees();
  r.pitchDeg = s.pitch() * kDegreesPerRadian;
  r.rollDeg = s.roll() * kDegreesPerRadian;
  r.verticalSpeed = sim_.flight().verticalSpeed();
  r.throttle = s.throttle;
  r.groundHeight = surfaceHeight(sim_.ground(), s.position.x, s.position.z);
  const TileKey tile = tileAt(terrainParams_, s.position.x, s.position.z);
  r.tileX = tile.x;
  r.tileZ = tile.z;
  r.boost = s.boost;
  r.crashed = s.crashed;
  r.crashCause = s.crashed ? crashCauseName(s.crashCause) : "";
  r.paused = sim_.paused() || hidden_;
  r.mouseCaptured = window_.mouseCaptured();
  r.cockpit = sim_.chase().viewMode() == ViewMode::Cockpit;
  r.cameraPosition = camera_.position;
  r.workers = host_.workerThreads();
  r.tiles = terrain_->liveTiles();
  r.pendingTiles = terrain_->pendingTiles();
  r.worstTerrainMs = worstTerrainMs_;
  r.holeFrames = holeFrames_;
  r.loadedFrame = loadedFrame_;
  r.coveredFrame = coveredFrame_;
  r.coveredSeconds = coveredSeconds_;
  r.drawCalls = drawStats_.drawCalls;
  r.triangles = drawStats_.triangles;
  r.terrainMB = drawStats_.terrainBytes / (1024.0 * 1024.0);
  r.patchesPerLevel.assign(std::begin(drawStats_.patchesPerLevel), std::end(drawStats_.patchesPerLevel));
  while (!r.patchesPerLevel.empty() && r.patchesPerLevel.back() == 0) r.patchesPerLevel.pop_back();
  r.lod = settings_.lod;
  r.detail = settings_.detail;
  r.air = airPresetName(settings_.air);
  r.shadows = shadowQualityName(shadowQuality_);
  r.shadowCascades = static_cast<int>(shadowSetup_.cascades.size());
  r.shadowDrawCalls = drawStats_.shadowDrawCalls;
  for (const TerrainDrawList& list : casters_) r.shadowPatches.push_back(static_cast<int>(list.patches.size()));
  const TreeDrawStats& trees = scene_.treeStats();
  r.trees = treeQualityName(terrainParams_.trees ? treeQuality() : TreeQuality::Off);
  r.treeMeshInstances = trees.meshInstances;
  r.treeCardInstances = trees.cardInstances;
  r.treeDrawCalls = trees.drawCalls;
  r.treeShadowDrawCalls = trees.shadowDrawCalls;
  r.treeTriangles = trees.triangles;
  r.treeMB = trees.bytes / (1024.0 * 1024.0);
  r.airSetupMs = airSetupMs_;
  r.airBakeMs = airBakeMs_;
  r.airBakes = airBakes_;
  r.airAltitude = airAltitude_;
  r.message = window_.seconds() < messageUntil_ ? message_ : std::string();
  return r;
}

bool App::frame() {
  applyHud(std::exchange(pendingHud_, HudActions{}));  // between frames, never while drawing
  handleEvents();
  // After the events: coming back from a hidden tab or a lost context restarts the clock.
  const double now = window_.seconds();
  const double realDt = std::max(0.0, now - lastTime_);
  lastTime_ = now;

  const bool running = !(hidden_ || contextLost_);
  const glm::dvec2 moved = window_.mouseDelta();  // always read, so motion never piles up
  if (running && !sim_.paused() && window_.mouseCaptured()) sim_.addMouse(moved, settings_.mouseSensitivity / 1000.0, settings_.invertPitch);
  const bool realTime = settings_.fixedDt <= 0.0;
  const int repairs = sim_.repairs();
  for (const Action a : sim_.advance(running ? (realTime ? realDt : settings_.fixedDt) : 0.0, realTime, window_.gamepad())) {
    act(a);
  }
  if (sim_.repairs() != repairs) say("The flight's numbers went wrong: started again above the ground");
  if (contextLost_) return true;  // paused until the browser restores the context

  camera_.position = sim_.chase().position();
  camera_.lookAlong(sim_.chase().front(), sim_.chase().up());
  const glm::ivec2 fb = window_.framebufferSize();
  if (fb.x > 0 && fb.y > 0) camera_.aspect = static_cast<float>(fb.x) / static_cast<float>(fb.y);
  if (terrainParams_.trees) treeBands_ = treeBands(treeQuality());
  // The far trees' tiles, no farther than the terrain is drawn.
  terrain_->setForestReach(terrainParams_.trees ? std::min<double>(treeBands_.cardEnd, range_.loadMetres) : 0.0);
  TerrainChanges changes = terrain_->update(camera_.position, camera_.front, TerrainBudget{});
  scene_.applyTerrain(changes);
  watchTerrain();

  if (settings_.air == AirPreset::Scattering) {
    if (airInFlight_.valid() && timer_.frames() >= airApplyFrame_) finishAirBake();
    if (!airInFlight_.valid() && std::fabs(camera_.position.y - airAltitude_) > airBand(airAltitude_)) {
      startAirBake(camera_.position.y);
    }
  }

  const FlightState shown = sim_.shownState();
  const bool cockpit = sim_.chase().viewMode() == ViewMode::Cockpit;
  const TerrainDrawList tiles = terrain_->drawList(camera_);
  if (coveredFrame_ == 0 && tiles.complete) {
    coveredFrame_ = timer_.frames() + 1;  // this frame
    coveredSeconds_ = window_.seconds() - startSeconds_;
  }
  castShadows();
  drawStats_ = scene_.draw(fb, SceneView{camera_, tiles, cockpit ? nullptr : &shown, sim_.time(),
                                         TerrainStyle{terrainParams_.preset, settings_.detail, settings_.wireframe},
                                         &shadowSetup_, &casters_, terrainParams_.trees ? &treeBands_ : nullptr});
  timer_.record(realDt);
  const FrameReport r = report();
  if (settings_.hud && fb.x > 0 && fb.y > 0) {
    scene_.beginHud();
    window_.imguiNewFrame();
    ImGui::NewFrame();
    pendingHud_ = drawHud(r, settings_, hud_, window_.uiScale());
    if (cockpit) drawCockpitInstruments(cockpitInstruments(camera_, sim_.flight().velocity()), r.stallWarning, window_.uiScale());
    ImGui::Render();
    scene_.drawHud();
  }
  if (host_.capabilities().statsExport) host_.publishStats(toJson(r));

  if (!settings_.screenshotDir.empty()) {  // every frame as drawn, before it is presented
    std::string error;
    const std::string path = frameShotPath(settings_.screenshotDir, timer_.frames());
    if (saveScreenshot(host_, fb, path, error).empty()) {
      host_.fatal("cannot write screenshot '" + path + "': " + error);
      exitCode_ = 1;
      close();
      return false;
    }
  }
  if (screenshotPending_) {  // the frame just drawn, before it is presented
    screenshotPending_ = false;
    std::string error;
    const std::string where = saveScreenshot(host_, fb, "", error);
    say(where.empty() ? "Screenshot failed: " + error : "Screenshot: " + where);
  }
  // The last frame: the run's count reached, or a stop signal (Ctrl+C) came.
  const int stop = host_.stopSignal();
  const bool last = (settings_.frames > 0 && timer_.frames() >= settings_.frames) || stop != 0;
  if (last) {  // reads the back buffer before it is presented
    exitCode_ = writeRunOutputs(host_, fb, settings_.screenshotPath, settings_.statsPath, toJson(r));
    if (stop != 0 && exitCode_ == 0) exitCode_ = 128 + stop;
    close();
  }
  window_.present();
  if (!firstFrameShown_) {
    firstFrameShown_ = true;
    host_.firstFrameShown();
  }
  return !last;
}

}  // namespace sky
