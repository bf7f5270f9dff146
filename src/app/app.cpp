#include "app/app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <imgui.h>

#include "core/sky/sky_model.h"
#include "render/frame.h"
#include "render/imgui_renderer.h"

namespace sky {

namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

}  // namespace

App::App(Platform& platform, const Settings& settings, const Settings& stored, std::vector<ScriptEvent> script)
    : platform_(platform), settings_(settings), stored_(stored), paused_(settings.startPaused) {
  if (!script.empty()) script_.emplace(std::move(script));
}

App::~App() {
  if (imgui_) {
    if (hudRenderer_) imguiRendererShutdown();
    platform_.imguiShutdown();
    ImGui::DestroyContext();
  }
}

GroundQuery App::ground() const {
  return [this](double x, double z) { return world_->terrain().heightAt(x, z); };
}

bool App::init(std::string& error) {
  PlatformConfig config;
  config.width = settings_.width;
  config.height = settings_.height;
  config.msaa = settings_.msaa;
  if (!platform_.init(config, error)) return false;

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the HUD's layout is fixed; no imgui.ini beside the binary
  ImGui::StyleColorsDark();
  platform_.imguiInit();
  imgui_ = true;
  hud_.wireframeAvailable = TerrainRenderer::wireframeSupported();
  if (!initGpu(error)) return false;
  platform_.setScriptHandler([this](const std::string& text) { return startScript(text); });

  regenerate();
  applyTimeOfDay();
  lastTime_ = platform_.seconds();
  return true;
}

// Everything that lives in the GL context; run again after a lost context is restored.
bool App::initGpu(std::string& error) {
  if (!terrainRenderer_.init(TerrainParams{}, settings_.shaderDir, error)) return false;
  if (!skyRenderer_.init(settings_.shaderDir, error)) return false;  // re-uploads the last baked sky
  lighting_.skyTexture = skyRenderer_.texture();  // the fog takes the sky's colour
  if (!aircraftRenderer_.init(settings_.shaderDir, error)) return false;
  renderer_ = glRendererName();
  hudRenderer_ = imguiRendererInit();
  if (!hudRenderer_) {
    error = "cannot initialise the HUD renderer";
    return false;
  }
  return true;
}

void App::onContextLost() {
  // Let go of every GL object now, while the lost context ignores the calls: after the
  // restore nothing refers to the old context's objects.
  contextLost_ = true;
  controls_.releaseAll();
  if (hudRenderer_) imguiRendererShutdown();
  hudRenderer_ = false;
  terrainRenderer_.release();
  skyRenderer_.release();
  aircraftRenderer_.release();
}

void App::onContextRestored() {
  // Rebuild every GL object, and stream the terrain again around where the plane is now
  // (the flight itself goes on where it was).
  std::string error;
  if (!initGpu(error)) {
    platform_.fatal("after the graphics context came back: " + error);
    return;
  }
  rebuildTerrain();
  contextLost_ = false;
  lastTime_ = platform_.seconds();
}

void App::rebuildTerrain() {
  StreamParams stream;
  stream.loadRadius = settings_.viewDistanceTiles;
  stream.unloadRadius = settings_.viewDistanceTiles + 2;
  world_.reset();  // joins the old workers before the new terrain starts
  world_ = std::make_unique<WorldTerrain>(settings_.seed, stream, platform_.workerThreads(), terrainRenderer_);
  applyViewDistance();
}

void App::regenerate() {
  rebuildTerrain();
  terrainWarm_ = false;

  const double heading = settings_.headingDegrees / kDegrees;
  // Without --pos: above the origin, lifted clear of the terrain there and ahead.
  const glm::dvec3 start = settings_.startPosition.value_or(glm::dvec3(0.0));
  flight_.reset(start, heading);
  if (!settings_.startPosition) flight_.respawn(ground());  // clear of the terrain ahead too
  snapToPlane();
}

void App::applyViewDistance() {
  const double viewMetres = settings_.viewDistanceTiles * tileSize(world_->terrain().params(), 0);
  // Automatic fog ends before the loaded edge, so the world's edge is never seen.
  const double fogEnd = settings_.fogEnd > 0.0 ? settings_.fogEnd : viewMetres * 0.92;
  const double fogStart = settings_.fogStart > 0.0 ? std::min(settings_.fogStart, fogEnd - 1.0) : fogEnd * 0.38;
  lighting_.fogStart = static_cast<float>(fogStart);
  lighting_.fogEnd = static_cast<float>(fogEnd);
  camera_.farPlane = static_cast<float>(viewMetres * 1.1);
}

std::string App::startScript(const std::string& text) {
  ScriptParseResult parsed = parseInputScript(text);
  if (!parsed.ok()) return parsed.error;
  // Script times count from now.
  for (ScriptEvent& e : parsed.events) e.time += simTime_;
  script_.emplace(std::move(parsed.events));
  scriptedAxes_ = FlightInput{};
  return {};
}

// Saves what the person changed in the panel (the lines that differ from `before`) on top of
// what was stored: values that came from the command line or a shared link stay this run's.
void App::saveSettings(const std::string& before) {
  if (settings_.frames > 0 && settings_.settingsPath.empty()) return;  // automation runs leave no trace
  std::istringstream old(before), now(serializeSettings(settings_));
  std::string a, b, changed;
  while (std::getline(old, a) && std::getline(now, b)) {
    if (a != b) changed += b + "\n";
  }
  stored_ = parseSettingsText(changed, stored_).settings;
  platform_.storeSettings(settings_.settingsPath, serializeSettings(stored_));
}

void App::applyTimeOfDay() {
  const SkyState sky = skyAt(settings_.timeOfDay);
  lighting_.sunDirection = sky.sunDirection;
  lighting_.sunColour = sky.sunColour;
  lighting_.ambient = sky.ambient;
  lighting_.fogColour = sky.horizonColour;
  skyRenderer_.setSky(sky);  // bakes the cube map: its horizon is this fog colour
}

// Evidence that streaming keeps up: once the first view has loaded, the worst main-thread
// time spent on terrain in a frame, and the frames with a hole on the ground track ahead
// (up to where the fog has nearly hidden the terrain).
void App::trackTerrain() {
  if (!terrainWarm_) {
    terrainWarm_ = world_->pendingTiles() == 0;
    return;
  }
  worstTerrainMs_ = std::max(worstTerrainMs_, world_->lastUpdateMs());
  const glm::dvec3 front = flight_.front();
  holeFrames_ += world_->missingAhead(flight_.state().position, front, lighting_.fogEnd * 0.8) > 0;
}

void App::respawn() {
  flight_.respawn(ground());
  snapToPlane();
}

// No interpolation from, and no camera swoop from, where the plane was before a jump.
void App::snapToPlane() {
  previousState_ = flight_.state();
  chase_.snapTo(flight_.state().position, flight_.front(), flight_.up(), ground());
}

// A key going down, from a person or a script: held keys steer, these keys act.
void App::keyDown(Key key) {
  controls_.setKey(key, true);
  switch (key) {
    case Key::R: respawn(); break;
    case Key::C: chase_.setViewMode(chase_.viewMode() == ViewMode::Chase ? ViewMode::Cockpit : ViewMode::Chase); break;
    case Key::P: paused_ = !paused_; break;
    case Key::F1: hud_.showHelp = !hud_.showHelp; break;
    case Key::Escape: platform_.setMouseCaptured(false); break;
    case Key::F12: screenshotPending_ = true; break;  // taken after this frame is drawn
    default: break;
  }
}

void App::handleEvents() {
  const bool imguiKeyboard = imgui_ && ImGui::GetIO().WantCaptureKeyboard;
  const bool imguiMouse = imgui_ && ImGui::GetIO().WantCaptureMouse;
  for (const InputEvent& e : platform_.pollEvents()) {
    switch (e.type) {
      case InputEvent::Type::KeyDown:
        if (imguiKeyboard && !platform_.mouseCaptured()) break;
        keyDown(e.key);
        break;
      case InputEvent::Type::KeyUp:
        controls_.setKey(e.key, false);
        break;
      case InputEvent::Type::MouseButtonDown:
        if (e.button == 0 && !imguiMouse && !platform_.mouseCaptured()) platform_.setMouseCaptured(true);
        break;
      case InputEvent::Type::FocusLost:
        controls_.releaseAll();
        break;
      case InputEvent::Type::Hidden:
        hidden_ = true;
        controls_.releaseAll();
        break;
      case InputEvent::Type::Visible:
        hidden_ = false;
        lastTime_ = platform_.seconds();  // no time jump on return
        break;
      case InputEvent::Type::ContextLost:
        onContextLost();  // no GL calls until it is back
        break;
      case InputEvent::Type::ContextRestored:
        onContextRestored();
        break;
    }
  }
}

void App::simulate(double dt) {
  if (script_) {
    script_->advanceTo(simTime_, [&](const ScriptEvent& e) {
      if (e.kind == ScriptEvent::Axis) {
        double* target = e.key_or_axis == "pitch" ? &scriptedAxes_.pitch
                       : e.key_or_axis == "roll"  ? &scriptedAxes_.roll
                       : e.key_or_axis == "yaw"   ? &scriptedAxes_.yaw
                                                  : &scriptedAxes_.throttle;
        *target = e.value;
        return;
      }
      const Key key = keyFromName(e.key_or_axis);
      if (e.kind == ScriptEvent::Press) {
        keyDown(key);
      } else {
        controls_.setKey(key, false);
      }
    });
  }
  const glm::dvec2 moved = platform_.mouseDelta();  // always read, so motion never piles up
  if (platform_.mouseCaptured() && dt > 0.0) controls_.addMouse(moved, flight_.params(), settings_);
  const FlightInput input = controls_.combine(platform_.gamepad(), scriptedAxes_);
  const int steps = stepper_.advance(dt);
  for (int i = 0; i < steps; ++i) {
    previousState_ = flight_.state();
    flight_.step(controls_.forStep(input, stepper_.step(), flight_.params()), stepper_.step(), ground());
    if (previousState_.crashed && !flight_.crashed()) snapToPlane();  // respawned after the delay
    ++simSteps_;
    simTime_ = static_cast<double>(simSteps_) * stepper_.step();  // no drift from summing steps
  }
}

void App::updateCamera(double dt) {
  const FlightState shown = interpolate(previousState_, flight_.state(), stepper_.alpha());
  chase_.update(shown.position, shown.front(), shown.up(), dt, ground());
  camera_.position = chase_.position();
  camera_.lookAlong(chase_.front(), chase_.up());
}

HudView App::hudView() const {
  HudView v;
  const FlightState& s = flight_.state();
  v.fps = timer_.lastMs() > 0 ? 1000.0 / timer_.lastMs() : 0.0;
  v.frameMs = timer_.lastMs();
  v.frameHistoryMs = timer_.historyMs();
  v.tiles = world_->liveTiles();
  v.pendingTiles = world_->pendingTiles();
  v.drawCalls = drawStats_.drawCalls;
  v.triangles = drawStats_.triangles;
  v.position = s.position;
  const TileKey tile = tileAt(world_->terrain().params(), s.position.x, s.position.z);
  v.tileX = tile.x;
  v.tileZ = tile.z;
  v.airspeed = s.speed;
  v.altitude = s.position.y;
  v.heightAboveGround = s.position.y - surfaceHeight(ground(), s.position.x, s.position.z);
  v.heading = s.headingDegrees();
  v.verticalSpeed = flight_.verticalSpeed();
  v.throttle = s.throttle;
  v.boost = s.boost;
  v.crashed = s.crashed;
  v.paused = paused_ || hidden_;
  v.mouseCaptured = platform_.mouseCaptured();
  v.renderer = renderer_;
  v.message = message_;
  return v;
}

void App::render() {
  const glm::ivec2 fb = platform_.framebufferSize();
  if (fb.x <= 0 || fb.y <= 0) return;  // minimised: nothing to draw into
  camera_.aspect = static_cast<float>(fb.x) / static_cast<float>(fb.y);
  beginFrame(fb, lighting_.fogColour);
  drawStats_ = terrainRenderer_.draw(camera_, lighting_, simTime_, settings_.wireframe);
  if (chase_.viewMode() != ViewMode::Cockpit) {
    aircraftRenderer_.draw(camera_, lighting_, interpolate(previousState_, flight_.state(), stepper_.alpha()));
    drawStats_.drawCalls += 1;
    drawStats_.triangles += aircraftRenderer_.triangleCount();
  }
  skyRenderer_.draw(camera_);  // last: fills only what the terrain and the plane left empty

  if (settings_.hud) {
    imguiRendererNewFrame();
    platform_.imguiNewFrame();
    ImGui::NewFrame();
    const std::string before = serializeSettings(settings_);
    const HudActions actions = drawHud(hudView(), settings_, hud_, platform_.uiScale());
    ImGui::Render();
    imguiRendererDraw();
    if (actions.settingsChanged) saveSettings(before);
    if (actions.regenerate) {
      regenerate();
    } else if (actions.viewChanged) {
      rebuildTerrain();
    }
    if (actions.fogChanged) applyViewDistance();
    if (actions.timeChanged) applyTimeOfDay();
  }
}

std::string App::statsJson() const {
  const FlightState& s = flight_.state();
  const glm::ivec2 fb = platform_.framebufferSize();
  JsonObject o;
  o.add("frames", timer_.frames())
      .add("meanFrameMs", timer_.meanMs())
      .add("worstFrameMs", timer_.worstMs())
      .add("renderer", renderer_)
      .add("width", fb.x)
      .add("height", fb.y)
      .add("seed", static_cast<long long>(settings_.seed))
      .add("timeOfDay", settings_.timeOfDay)
      .add("simTime", simTime_)
      .addArray("position", {s.position.x, s.position.y, s.position.z})
      .add("speed", s.speed)
      .add("headingDeg", s.headingDegrees())
      .add("pitchDeg", flight_.pitch() * kDegrees)
      .add("rollDeg", flight_.roll() * kDegrees)
      .add("groundHeight", surfaceHeight(ground(), s.position.x, s.position.z))
      .add("crashed", s.crashed)
      .add("paused", paused_ || hidden_)
      .add("workers", platform_.workerThreads())
      .add("tiles", world_->liveTiles())
      .add("pendingTiles", world_->pendingTiles())
      .add("worstTerrainMs", worstTerrainMs_)
      .add("holeFrames", holeFrames_)
      .add("drawCalls", drawStats_.drawCalls)
      .add("triangles", drawStats_.triangles)
      .addArray("cameraPosition", {camera_.position.x, camera_.position.y, camera_.position.z});
  return o.str();
}

void App::finish() {
  const glm::ivec2 fb = platform_.framebufferSize();
  if (!settings_.screenshotPath.empty()) {
    const std::string where = fb.x > 0 && fb.y > 0 ? platform_.saveImage(settings_.screenshotPath, fb.x, fb.y, readFrame(fb))
                                                   : std::string();
    if (where.empty()) {
      platform_.fatal("cannot write screenshot '" + settings_.screenshotPath + "'");
      exitCode_ = 1;
    } else {
      std::printf("skyscape: screenshot written to %s\n", where.c_str());
    }
  }
  if (!settings_.statsPath.empty()) {
    std::ofstream out(settings_.statsPath);
    out << statsJson() << "\n";
    if (!out) {
      platform_.fatal("cannot write stats '" + settings_.statsPath + "'");
      exitCode_ = 1;
    }
  }
}

bool App::frame() {
  const double now = platform_.seconds();
  const double realDt = std::max(0.0, now - lastTime_);
  lastTime_ = now;
  handleEvents();

  double dt = settings_.fixedDt > 0.0 ? settings_.fixedDt : realDt;
  const bool running = !(paused_ || hidden_ || contextLost_);
  simulate(running ? dt : 0.0);
  updateCamera(running ? std::min(dt, 0.25) : 0.0);
  if (contextLost_) return true;  // paused until the browser restores the context
  world_->update(camera_.position, camera_.front, TerrainBudget{});
  trackTerrain();
  render();
  timer_.record(realDt);
  platform_.publishStats(statsJson());

  if (screenshotPending_) {  // the frame just drawn, before it is presented
    screenshotPending_ = false;
    const glm::ivec2 fb = platform_.framebufferSize();
    const std::string where = fb.x > 0 && fb.y > 0 ? platform_.saveImage("", fb.x, fb.y, readFrame(fb)) : std::string();
    message_ = where.empty() ? "Screenshot failed" : "Screenshot: " + where;
  }
  const bool last = settings_.frames > 0 && timer_.frames() >= settings_.frames;
  if (last) finish();  // reads the back buffer before it is presented
  platform_.present();
  if (!firstFrameShown_) {
    firstFrameShown_ = true;
    platform_.firstFrameShown();
  }
  return !last;
}

}  // namespace sky
