#include "core/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sky {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

bool finite(const FlightState& s) {
  return finite(s.position) && finite(s.velocity) && finite(s.bodyRate) && std::isfinite(s.speed) &&
         std::isfinite(s.orientation.w) && std::isfinite(s.orientation.x) && std::isfinite(s.orientation.y) &&
         std::isfinite(s.orientation.z);
}

Simulation::Simulation(GroundQuery ground)
    : ground_(std::move(ground)) {}

void Simulation::start(const glm::dvec3& position, double headingRadians, bool clearOfTerrain) {
  stopReplay();
  RecordedEvent e;
  e.kind = RecordedEvent::Kind::Start;
  e.position = position;
  e.heading = headingRadians;
  e.clearOfTerrain = clearOfTerrain;
  record(e);
  flight_.reset(position, headingRadians);
  if (clearOfTerrain) flight_.respawn(ground_);
  snapToPlane();
}

void Simulation::park(const glm::dvec3& wheels, double headingRadians) {
  stopReplay();
  RecordedEvent e;
  e.kind = RecordedEvent::Kind::Park;
  e.position = wheels;
  e.heading = headingRadians;
  record(e);
  flight_.park(wheels, headingRadians);
  snapToPlane();
}

void Simulation::respawn() {
  RecordedEvent e;
  e.kind = RecordedEvent::Kind::Respawn;
  record(e);
  flight_.respawn(ground_);
  snapToPlane();
}

void Simulation::setFlightModel(FlightPreset model, bool assist) {
  if (model == flight_.params().model && assist == flight_.params().levelAssist) return;
  RecordedEvent e;
  e.kind = RecordedEvent::Kind::Model;
  e.flight = model;
  e.assist = assist;
  record(e);
  FlightParams p = flight_.params();
  p.model = model;
  p.levelAssist = assist;
  flight_.setParams(p);
  previous_ = flight_.state();
}

void Simulation::record(RecordedEvent e) {
  e.step = recordedSteps();
  recorder_.add(e);
}

void Simulation::beginRecording(RecordedWorld world, bool forReplay) {
  if (!forReplay && recorder_.begun() && recorder_.world().sameGround(world)) return;
  world.flight = flight_.params().model;
  world.assist = flight_.params().levelAssist;
  recorder_.begin(world);
  recordingStart_ = steps_;
  if (forReplay) return;  // its first change is the recorded flight's state
  RecordedEvent e;
  e.kind = RecordedEvent::Kind::State;
  e.state = flight_.state();
  e.flightTime = flight_.time();
  record(e);
}

void Simulation::replay(Recording recording) {
  player_.reset();
  replayEnded_ = false;
  setFlightModel(recording.world.flight, recording.world.assist);
  replayInput_ = FlightInput{};
  player_.emplace(std::move(recording));
  beginRecording(player_->recording().world, true);
  player_->applyDue([this](const RecordedEvent& e) { applyRecorded(e); });  // its first start, now
}

void Simulation::applyRecorded(const RecordedEvent& e) {
  applying_ = true;
  switch (e.kind) {
    case RecordedEvent::Kind::Input: replayInput_ = e.input; break;
    case RecordedEvent::Kind::Start: start(e.position, e.heading, e.clearOfTerrain); break;
    case RecordedEvent::Kind::Park: park(e.position, e.heading); break;
    case RecordedEvent::Kind::Respawn: respawn(); break;
    case RecordedEvent::Kind::Model: setFlightModel(e.flight, e.assist); break;
    case RecordedEvent::Kind::State:
      record(e);
      flight_.restore(e.state, e.flightTime);
      snapToPlane();
      break;
  }
  applying_ = false;
}

// No interpolation from, and no camera swoop from, where the plane was before a jump.
void Simulation::snapToPlane() {
  previous_ = flight_.state();
  chase_.snapTo(flight_.state().position, flight_.front(), flight_.up(), ground_);
}

Action Simulation::act(Action action) {
  switch (action) {
    case Action::Respawn:
      if (!player_) respawn();  // a replay flies as it was recorded
      return Action::None;
    case Action::ToggleView:
      chase_.setViewMode(chase_.viewMode() == ViewMode::Chase ? ViewMode::Cockpit : ViewMode::Chase);
      return Action::None;
    case Action::Pause: paused_ = !paused_; return Action::None;
    default: return isHeld(action) ? Action::None : action;
  }
}

Action Simulation::press(Key key, InputSource source) {
  controls_.setKey(key, true, source);
  return act(actionFor(key));
}

void Simulation::playScript(std::vector<ScriptEvent> events) {
  for (ScriptEvent& e : events) e.time += time_;
  script_.emplace(std::move(events));
  scriptedAxes_ = FlightInput{};
  controls_.releaseScript();
}

std::string Simulation::playScript(std::string_view text) {
  ScriptParseResult parsed = parseInputScript(text);
  if (!parsed.ok()) return parsed.error;
  playScript(std::move(parsed.events));
  return {};
}

std::vector<Action> Simulation::advance(double seconds, bool realTime, const GamepadState& pad) {
  if (!(seconds > 0.0)) seconds = 0.0;
  if (realTime) seconds = std::min(seconds, kMaxRealFrameSeconds);
  std::vector<Action> actions;
  const auto deliver = [&](const ScriptEvent& e) {
    switch (e.kind) {
      case ScriptEvent::Axis: {
        double* target[] = {&scriptedAxes_.pitch, &scriptedAxes_.roll, &scriptedAxes_.yaw, &scriptedAxes_.throttle};
        *target[static_cast<int>(e.axis)] = e.value;
        break;
      }
      case ScriptEvent::Press:
        if (const Action a = press(e.key, InputSource::Script); a != Action::None) actions.push_back(a);
        break;
      case ScriptEvent::Release: release(e.key, InputSource::Script); break;
      case ScriptEvent::Set: settings_.push_back(e); break;
    }
  };
  if (script_) script_->advanceTo(time_, deliver);  // what is due now, even with no step to run
  const int steps = stepper_.advance(paused_ ? 0.0 : seconds);
  for (int i = 0; i < steps; ++i) {
    // A script acts at its own times, whatever the frame length.
    if (script_) script_->advanceTo(time_, deliver);
    if (paused_) break;  // a scripted P: not one step more
    // The step's controls: the replay's, or the person's and the script's, on the recording's
    // grid either way (so that the recording flies the same numbers).
    FlightInput input;
    if (player_) {
      player_->applyDue([this](const RecordedEvent& e) { applyRecorded(e); });
      input = lastInput_ = replayInput_;
    } else {
      lastInput_ = controls_.combine(pad, scriptedAxes_);
      input = quantized(controls_.forStep(lastInput_, stepper_.step(), flight_.params()));
    }
    recorder_.input(recordedSteps(), input);
    previous_ = flight_.state();
    flight_.step(input, stepper_.step(), ground_);
    if (!finite(flight_.state())) {
      // A state that is not a number would poison the camera, the air's tables and the terrain's
      // streaming: start again above the ground instead, and say so (the same in a replay, so
      // not recorded).
      const bool good = finite(previous_);
      flight_.reset(good ? previous_.position : glm::dvec3(0.0), good ? previous_.yaw() : 0.0);
      flight_.respawn(ground_);
      snapToPlane();
      ++repairs_;
    }
    if (previous_.crashed && !flight_.crashed()) snapToPlane();  // respawned after the delay
    ++steps_;
    time_ = static_cast<double>(steps_) * stepper_.step();  // no drift from summing steps
    if (player_) {
      player_->stepped();
      if (player_->done()) {  // paused at its end; the person's controls from the next step
        player_.reset();
        replayEnded_ = paused_ = true;
      }
    }
  }
  const FlightState shown = shownState();
  chase_.update(shown.position, shown.front(), shown.up(), paused_ ? 0.0 : std::min(seconds, kMaxRealFrameSeconds),
                ground_);
  return actions;
}

FlightState Simulation::shownState() const { return interpolate(previous_, flight_.state(), stepper_.alpha()); }

}  // namespace sky
