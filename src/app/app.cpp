#include "app/app.h"

#include <algorithm>
#include <utility>

#include <imgui.h>

#include "app/flight_world.h"
#include "app/outputs.h"
#include "app/replays.h"
#include "app/report_parts.h"
#include "core/report/heap.h"
#include "core/sky/sky_model.h"

namespace sky {

App::App(Window& window, Host& host, const Settings& settings, const StoredSettings& stored, std::vector<ScriptEvent> script,
         std::optional<Recording> replay)
    : window_(window), host_(host), settings_(settings), keeper_(settings, stored), air_(host.capabilities().backgroundBakes),
      replay_(std::move(replay)) {
  sim_.setPaused(settings.startPaused);
  if (!script.empty()) sim_.playScript(std::move(script));
}

App::~App() {
  scene_.release();
  imgui_.reset();  // after the renderer, whose HUD drawing uses its context
}

bool App::init(std::string& error) {
  startupStep("settings");
  const WindowConfig config{settings_.width, settings_.height, settings_.msaa};
  if (!window_.open(config, error)) return false;

  imgui_ = std::make_unique<HudContext>(window_);
  hud_.fit(host_.capabilities(), SceneRenderer::wireframeSupported());
  startupStep("window");
  return startNext();  // the next step's name: it and the rest run a step a frame, before the first frame's own
}

// The start after the window, a step at a time (kStartingSteps), each named by the host first:
// a browser shows its loading screen's text only between frames.
bool App::startNext() {
  switch (starting_++) {  // 0: only the first step's name
    case 1:
      sound_.open(host_, settings_);
      landings_.open(host_, settings_.settingsPath, usesSavedSettings(settings_));
      newWorld();
      if (replay_) say(startReplay(sim_, *std::exchange(replay_, std::nullopt)));
      air_.start(settings_, sim_.chase().position().y, range_.farPlane);  // meanwhile, where it can
      if (showsStartPanel(settings_)) start_.show(startRunway_, settings_.flight, settings_.seed, sim_.flight().params().rotateSpeed);
      break;
    case 2:
      if (std::string error; !scene_.init(terrainParams_, settings_.shaderDir, error)) return failed(error);
      startupStep("scene");
      applyViewRange();  // the fog, now that the scene exists
      break;
    case 3:
      air_.setTime(scene_, settings_, sim_.chase().position().y, range_.farPlane);
      startupStep("air");
      if (host_.capabilities().runtimeScripts) host_.setScriptHandler([this](const std::string& text) { return sim_.playScript(text); });
      lastTime_ = window_.seconds();
  }
  host_.startingStep(kStartingSteps[starting_ - 1], static_cast<float>(starting_ - 1) / kStartingStepCount);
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
  terrainParams_ = worldParams(terrainParams_, settings_, treeQuality() != TreeQuality::Off);
  terrain_ = std::make_unique<TerrainPipeline>(settings_.seed, range_, host_.workerThreads(), terrainParams_);
  connectWorld(sim_, terrain_->sharedTerrain(), terrainParams_.trees, settings_.timeOfDay);
  streaming_.restart(window_.seconds());
}

void App::newWorld() {
  sim_.chooseFlightModel(settings_.flight, settings_.assist);  // first: the world's recording begins with it
  streamTerrain();
  startupStep("world");
  map_.newWorld();
  if (std::string told = startFlight(sim_, terrain_->terrain(), settings_, startRunway_); !told.empty()) say(std::move(told));
  startupStep("start");
}

void App::applyStart(StartChoice choice) {
  if (choice == StartChoice::None) return;
  start_.dismiss();
  if (choice == StartChoice::PickPlace && !map_.open()) toggleMap();
  hud_.openSettings = choice == StartChoice::Settings;
}

void App::applyViewRange() {
  range_ = viewRangeFor(terrainParams_, settings_.viewDistance, settings_.fogStart, settings_.fogEnd, settings_.lod);
  scene_.setFog(range_);
  camera_.farPlane = static_cast<float>(range_.farPlane);
  air_.setReach(scene_, settings_, range_.farPlane);
}

void App::saveSettings() {
  std::string message;
  const SettingsKeeper::Saved saved = keeper_.save(settings_, host_, message);
  if (!message.empty()) say(message);
  if (saved == SettingsKeeper::Saved::Saved) message_.clearIf("Settings not saved");
}

void App::applyHud(const HudActions& actions) {
  settings_ = clampSettings(settings_);  // typed values obey the flags' limits
  if (actions.settingsChanged) saveSettings();
  sim_.chooseFlightModel(settings_.flight, settings_.assist);  // from the panel; nothing when unchanged
  if (actions.regenerate || !sameWorld(terrainParams_, settings_)) {
    newWorld();
  } else if (actions.viewChanged || (treeQuality() != TreeQuality::Off) != terrainParams_.trees) {
    streamTerrain();
  } else if (actions.fogChanged) {
    applyViewRange();
  }
  if (actions.timeChanged) air_.setTime(scene_, settings_, sim_.chase().position().y, range_.farPlane);
  if (actions.toggleMap) toggleMap();
  if (actions.saveFlight || actions.shareFlight) say(keepFlight(sim_, host_, actions.shareFlight));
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
    case Action::Map: toggleMap(); break;
    case Action::Mute: say(sound_.toggleMute()); break;
    default: break;
  }
}

void App::handleEvents() {
  const ImGuiIO& imgui = ImGui::GetIO();  // what the HUD's windows take
  for (const InputEvent& e : window_.pollEvents()) {
    switch (e.type) {
      case InputEvent::Type::KeyDown:
        if (imgui.WantCaptureKeyboard && !window_.mouseCaptured()) break;
        start_.dismiss();  // and the key does what it does
        act(sim_.press(e.key, InputSource::Person));
        break;
      case InputEvent::Type::KeyUp: sim_.release(e.key, InputSource::Person); break;
      case InputEvent::Type::MouseButtonDown:
        if (imgui.WantCaptureMouse) break;  // the HUD's, the map's or the start panel's buttons
        start_.clickedView();
        if (e.button == 0 && !window_.mouseCaptured()) window_.setMouseCaptured(true);
        break;
      case InputEvent::Type::Hidden:  // and its keys are let go
        hidden_ = true;
        [[fallthrough]];
      case InputEvent::Type::FocusLost: sim_.releasePerson(); break;
      case InputEvent::Type::Visible:
        hidden_ = false;
        lastTime_ = window_.seconds();  // no time jump on return
        break;
      case InputEvent::Type::ContextLost: onContextLost(); break;  // no GL calls until it is back
      case InputEvent::Type::ContextRestored: onContextRestored(); break;
    }
  }
}

void App::close() {
  if (std::exchange(pendingHud_, HudActions{}).settingsChanged) saveSettings();  // an edit in the last frame
  if (!sound_.finish(host_)) exitCode_ = 1;
  if (!settings_.recordPath.empty() && !writeRecording(sim_, settings_.recordPath, host_)) exitCode_ = 1;
}

FrameReport App::report() const {
  FrameReport r;
  reportTimer(r, timer_);
  reportFlight(r, sim_, terrainParams_);
  reportDrawing(r, drawStats_, scene_, shadows_);
  reportSettings(r, settings_);
  streaming_.report(r);
  air_.report(r);
  sound_.report(r, settings_.volume);
  reportHud(r, hud_, settings_, window_);
  r.heapMBByMinute = heap_.megabytes();
  r.paused = sim_.paused() || hidden_;
  r.cameraPosition = camera_.position;
  reportAirfield(r, airfields_, settings_.seed);
  landings_.report(r, settings_.seed);  // after the airfield: its runway's record
  reportTiles(r, *terrain_, host_.workerThreads());
  reportWorld(r, terrainParams_, treeQuality());
  r.message = message_.shown(window_.seconds());
  r.startRunway = startRunway_;
  r.startupMs = startup_.steps();
  return r;
}

bool App::frame() {
  if (starting_ < kStartingStepCount) return startNext();
  applyHud(std::exchange(pendingHud_, HudActions{}));  // between frames, never while drawing
  if (const std::optional<MapPick> pick = map_.apply()) say(lineUpFlight(sim_, *pick, settings_.flight, settings_.seed, startRunway_));
  handleEvents();
  // After the events: coming back from a hidden tab or a lost context restarts the clock.
  const double realDt = std::max(0.0, window_.seconds() - lastTime_);
  lastTime_ += realDt;  // the clock never runs backwards
  const bool running = !(hidden_ || contextLost_);
  const glm::dvec2 moved = window_.mouseDelta();  // always read, so motion never piles up
  sim_.setInvertPitch(settings_.invertPitch);
  if (running && !sim_.paused() && window_.mouseCaptured()) sim_.addMouse(moved, settings_.mouseSensitivity / 1000.0, settings_.invertPitch);
  const bool realTime = settings_.fixedDt <= 0.0;
  const int repairs = sim_.repairs();
  for (const Action a : sim_.advance(running ? (realTime ? realDt : settings_.fixedDt) : 0.0, realTime, window_.gamepad())) act(a);
  for (const ScriptEvent& set : sim_.takeSettings()) applyHud(scriptedSetting(set, settings_));  // a script's set lines
  if (sim_.repairs() != repairs) say("The flight's numbers went wrong: started again above the ground");
  sound_.hear(sim_, sim_.paused() || hidden_, settings_.volume);
  heap_.sample(sim_.time());
  if (std::string told = landings_.update(sim_.flight(), terrain_->terrain(), settings_.seed, host_); !told.empty()) say(std::move(told));
  map_.record(sim_.time(), sim_.flight().state().position);
  if (contextLost_) return true;  // paused until the browser restores the context

  const glm::ivec2 fb = window_.framebufferSize();
  viewFromChase(camera_, sim_.chase(), fb);
  if (terrainParams_.trees) treeBands_ = treeBands(treeQuality());
  // The far trees' tiles, no farther than the terrain is drawn.
  terrain_->setForestReach(terrainParams_.trees ? std::min<double>(treeBands_.cardEnd, range_.loadMetres) : 0.0);
  TerrainChanges changes = terrain_->update(camera_.position, camera_.front, terrainBudgetAfter(realDt, !streaming_.covered()));
  scene_.applyTerrain(changes);
  startupStep("terrain");
  streaming_.afterUpdate(*terrain_, timer_.frames(), sim_.flight().state(), range_.fogEnd * 0.8);
  if (settings_.air == AirPreset::Scattering) {
    air_.update(scene_, timer_.frames(), skyAt(settings_.timeOfDay).sunDirection, camera_.position.y, range_.farPlane);
  }

  const FlightState shown = sim_.shownState();
  const bool cockpit = sim_.chase().viewMode() == ViewMode::Cockpit;
  const TerrainDrawList tiles = terrain_->drawList(camera_);
  airfieldsWithin(terrain_->terrain(), glm::dvec2(camera_.position.x, camera_.position.z), kRunwaysSeen, airfields_);
  streaming_.drawList(tiles.complete, timer_.frames(), window_.seconds());
  shadows_.cast(camera_, scene_.lightDirection(),  // the sun's, or the moon's at night
                resolvedShadows(settings_, host_.capabilities().autoShadows), *terrain_);
  drawStats_ = scene_.draw(fb, SceneView{camera_, tiles, cockpit ? nullptr : &shown, sim_.time(),
                                         TerrainStyle{terrainParams_.preset, settings_.detail, settings_.wireframe, &airfields_},
                                         &shadows_.setup, &shadows_.casters, terrainParams_.trees ? &treeBands_ : nullptr,
                                         sunPath(settings_.timeOfDay).y < 0.0f ? &shown : nullptr,
                                         &runwayLights_.of(airfields_, terrain_->terrain())});
  timer_.record(realDt);
  startupStep("draw");
  const glm::dvec2 plane(shown.position.x, shown.position.z);
  if (map_.open()) map_.update(terrain_->terrain(), settings_.seed, plane);
  FrameReport r = report();
  if (settings_.hud && fb.x > 0 && fb.y > 0) {
    scene_.beginHud();
    window_.imguiNewFrame();
    ImGui::NewFrame();
    pendingHud_ = drawHud(r, settings_, hud_, window_.uiScale());
    applyStart(start_.draw(window_.uiScale(), hud_.touchScreen, hud_.shown != HudLayout::Hidden, hud_.rect));
    map_.draw(map_.open() ? scene_.mapPicture(map_.picture()) : 0, plane, shown.yaw(), window_.uiScale(), hud_.topRightInset,
              hud_.rect[0] + hud_.rect[2]);
    if (cockpit) drawCockpit(camera_, sim_.flight().velocity(), r, window_.uiScale());
    ImGui::Render();
    scene_.drawHud();
  }
  map_.report(r, settings_.hud);  // where this frame's map drew the airfields, with the picture it says is ready
  start_.report(r);
  if (host_.capabilities().statsExport) host_.publishStats(toJson(r));

  // Read from the back buffer before it is presented.
  const FrameOutputs out = writeFrameOutputs(host_, settings_, fb, timer_.frames(), std::exchange(screenshotPending_, false),
                                             [&r] { return toJson(r); });
  if (!out.message.empty()) say(out.message);
  if (out.last) {
    exitCode_ = out.exitCode;
    close();
  }
  window_.present();
  if (startup_.frameShown(window_.seconds(), streaming_.covered())) host_.firstFrameShown();
  return !out.last;
}

}  // namespace sky
