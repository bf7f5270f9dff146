// Everything that moves, with no GL and no window in it: the controls (keys from a person or
// a script, mouse, gamepad), script playback, the fixed-rate stepper, the flight model and
// the chase camera. The app feeds it input and frame time and reads back what to draw; the
// unit tests drive it the same way.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "core/flight/chase_camera.h"
#include "core/flight/fixed_step.h"
#include "core/flight/flight_model.h"
#include "core/input/controls.h"
#include "core/input/input_script.h"
#include "core/sim/replay.h"

namespace sky {

// The longest real frame that is simulated in full (seconds): after a pause, a breakpoint or
// a hidden browser tab the world must not teleport. Fixed steps (--dt) are always simulated.
inline constexpr double kMaxRealFrameSeconds = 0.25;

class Simulation {
 public:
  explicit Simulation(GroundQuery ground = {});

  // A new world (or the first): the ground the plane and the camera stay above.
  void setGround(GroundQuery ground) { ground_ = std::move(ground); }
  // What stands on it (the trees): the plane crashes into these too.
  void setObstacles(ObstacleQuery obstacles) { flight_.setObstacles(std::move(obstacles)); }
  void setRunways(RunwayQuery runways) { flight_.setRunways(std::move(runways)); }
  // Level flight from `position`; with `clearOfTerrain`, lifted clear of the terrain there
  // and ahead. The camera jumps to the plane.
  void start(const glm::dvec3& position, double headingRadians, bool clearOfTerrain);
  void respawn();  // asked for (R): recorded
  // Aero: standing on its wheels at `wheels` (the ground's point), the lever closed; the arcade
  // model, which cannot stand, flies off from there (FlightModel::park). The camera jumps to it.
  void park(const glm::dvec3& wheels, double headingRadians);

  // A key going down or up, from a person or a script. Returns the action the app must take
  // (help, screenshot, mouse release); Action::None when the simulation handled it (steering,
  // respawn, view, pause).
  Action press(Key key, InputSource source);
  void release(Key key, InputSource source) {
    if (source == InputSource::Person) {
      controls_.releaseByPerson(key);
    } else {
      controls_.setKey(key, false, source);
    }
  }
  void releasePerson() { controls_.releasePerson(); }  // focus lost, page hidden
  void setInvertPitch(bool invert) { controls_.setInvertPitch(invert); }  // the pitch keys' sense
  void addMouse(const glm::dvec2& pixels, double radiansPerPixel, bool invertPitch) {
    controls_.addMouse(pixels, radiansPerPixel, invertPitch, flight_.params());
  }
  // Which flight model flies (flight_preset.h) and, for aero, whether the assist is on.
  void setFlightModel(FlightPreset model, bool assist);
  // The person's choice of it (the settings, asked every frame): applied when it changes, and
  // not during a replay, which flies its own.
  void chooseFlightModel(FlightPreset model, bool assist) {
    if (chosen_ == std::pair(model, assist)) return;
    chosen_ = std::pair(model, assist);
    if (!player_) setFlightModel(model, assist);
  }

  // Every flight is recorded (replay.h): a new world begins a new recording (the same world
  // again, as a view change makes it, goes on with the one there is), with the world's seed,
  // terrain and trees from the caller (the flight model is this simulation's), the flight's state
  // first; its starts, respawns, model changes and each step's controls follow. (`forReplay`:
  // replay()'s own, anew whatever the world, its first change the one the replay applies first.)
  void beginRecording(RecordedWorld world, bool forReplay = false);
  const Recorder& recorder() const { return recorder_; }
  std::int64_t recordedSteps() const { return steps_ - recordingStart_; }
  std::vector<std::uint8_t> recordingFile() const { return recorder_.file(recordedSteps()); }
  // Flies `recording` (in its world: the caller made it so, with the ground, trees and runways
  // it names) from its first start, step by step, to the same state bits as when it was
  // recorded, and records it again; the person's flight controls wait until it ends (view,
  // pause and the app's keys work meanwhile). A start from elsewhere (the map) ends it.
  void replay(Recording recording);
  const RecordingPlayer* replaying() const { return player_ ? &*player_ : nullptr; }
  // A replay flew to its end (and paused there: P flies on, recorded), and nothing started since.
  bool replayEnded() const { return replayEnded_; }
  bool paused() const { return paused_; }  // P: nothing moves until P again
  void setPaused(bool paused) { paused_ = paused; }
  // Plays a script from now on (its times count from the current simulated time), in place of
  // the one before: its keys and axes are let go.
  void playScript(std::vector<ScriptEvent> events);
  std::string playScript(std::string_view text);  // "" or the parse error

  // Advances by a frame of `seconds` (a real frame time is clamped to kMaxRealFrameSeconds,
  // a fixed one is simulated in full), then eases the camera. Script events act at their own
  // fixed step (a scripted P stops the steps there). Returns the app's actions that the script
  // pressed on the way, in order. `seconds` = 0 or paused: nothing moves.
  std::vector<Action> advance(double seconds, bool realTime, const GamepadState& pad);
  // The settings a script's `set` lines asked for since the last call, in order (the app
  // applies them as the settings panel's changes).
  std::vector<ScriptEvent> takeSettings() { return std::exchange(settings_, {}); }

  const FlightModel& flight() const { return flight_; }
  const FlightInput& lastInput() const { return lastInput_; }  // the last step's, combined (keys, pad, script)
  const ChaseCamera& chase() const { return chase_; }
  FlightState shownState() const;  // interpolated between the last two fixed steps
  double time() const { return time_; }  // seconds simulated, counted in whole steps
  // Steps whose flight state came out not finite (NaN or infinite) and were started again above
  // the ground where the last good state was: 0 unless something went wrong.
  int repairs() const { return repairs_; }
  const GroundQuery& ground() const { return ground_; }

 private:
  void snapToPlane();
  Action act(Action action);  // the simulation's own actions; the others are returned
  void record(RecordedEvent e);  // at this step
  void applyRecorded(const RecordedEvent& e);
  void stopReplay() {
    if (applying_) return;
    player_.reset();
    replayEnded_ = false;
  }

  GroundQuery ground_;
  Controls controls_;
  FlightModel flight_;
  FlightState previous_;
  FixedStepper stepper_;
  ChaseCamera chase_;
  std::optional<ScriptPlayer> script_;
  FlightInput scriptedAxes_;
  FlightInput lastInput_;
  std::vector<ScriptEvent> settings_;  // set lines delivered, for takeSettings
  long long steps_ = 0;
  double time_ = 0.0;
  bool paused_ = false;
  int repairs_ = 0;
  Recorder recorder_;
  long long recordingStart_ = 0;  // steps_ when it began
  std::optional<RecordingPlayer> player_;
  FlightInput replayInput_;  // the replay's controls, from its last change
  bool applying_ = false;    // a replayed change is being applied
  bool replayEnded_ = false;
  std::optional<std::pair<FlightPreset, bool>> chosen_;  // chooseFlightModel's last
};

// Every number of the state is finite.
bool finite(const FlightState& s);

}  // namespace sky
