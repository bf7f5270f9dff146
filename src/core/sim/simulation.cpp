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
  flight_.reset(position, headingRadians);
  if (clearOfTerrain) flight_.respawn(ground_);
  snapToPlane();
}

void Simulation::park(const glm::dvec3& wheels, double headingRadians) {
  flight_.park(wheels, headingRadians);
  snapToPlane();
}

void Simulation::respawn() {
  flight_.respawn(ground_);
  snapToPlane();
}

// No interpolation from, and no camera swoop from, where the plane was before a jump.
void Simulation::snapToPlane() {
  previous_ = flight_.state();
  chase_.snapTo(flight_.state().position, flight_.front(), flight_.up(), ground_);
}

Action Simulation::act(Action action) {
  switch (action) {
    case Action::Respawn: respawn(); return Action::None;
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
    const FlightInput input = lastInput_ = controls_.combine(pad, scriptedAxes_);
    previous_ = flight_.state();
    flight_.step(controls_.forStep(input, stepper_.step(), flight_.params()), stepper_.step(), ground_);
    if (!finite(flight_.state())) {
      // A state that is not a number would poison the camera, the air's tables and the terrain's
      // streaming: start again above the ground instead, and say so.
      const bool good = finite(previous_);
      flight_.reset(good ? previous_.position : glm::dvec3(0.0), good ? previous_.yaw() : 0.0);
      respawn();
      ++repairs_;
    }
    if (previous_.crashed && !flight_.crashed()) snapToPlane();  // respawned after the delay
    ++steps_;
    time_ = static_cast<double>(steps_) * stepper_.step();  // no drift from summing steps
  }
  const FlightState shown = shownState();
  chase_.update(shown.position, shown.front(), shown.up(), paused_ ? 0.0 : std::min(seconds, kMaxRealFrameSeconds),
                ground_);
  return actions;
}

FlightState Simulation::shownState() const { return interpolate(previous_, flight_.state(), stepper_.alpha()); }

}  // namespace sky
