// Recorded flights (docs/replays.md). A flight is a pure function of its world, its starts and
// the inputs of each fixed step: the simulation records those as they happen, and a recording
// played back gives the same flight state, bit for bit, on every target (the flight's path uses
// core/math/portable.h, the build contracts no multiply-add, and the ground is the height
// function, not what the streamer has loaded).
//
// A recording keeps what changes, at the step it changes: the step's controls (quantized, in the
// flight as in the file, so both fly the same numbers), a start or a parked start (with its
// position and heading), a respawn, the flight model, and first the flight's whole state as the
// recording began (in mid-flight where the world's trees were turned on or off). The file: "SKYR", the format's version, the
// world (seed, terrain preset, erosion, airfields, trees), the flight model, the time of day, then
// the changes as (steps since the last, kind, what changed), the steps in all and an FNV-1a hash
// of every byte before it. Compact: a two-minute keyboard flight is a few kilobytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "core/flight/flight_model.h"
#include "core/flight/flight_preset.h"
#include "core/terrain/terrain_preset.h"

namespace sky {

inline constexpr std::uint8_t kRecordingFormat = 1;  // the version this build writes and reads
inline constexpr double kInputQuantum = 1.0 / 4096.0;  // a step's axes are multiples of this

// What a flight depends on besides its starts and inputs.
struct RecordedWorld {
  // The same world for a flight (the time of day and the flight model aside).
  bool sameGround(const RecordedWorld& o) const {
    return seed == o.seed && terrain == o.terrain && erosion == o.erosion && airfields == o.airfields && trees == o.trees;
  }
  std::uint32_t seed = 1;
  TerrainPreset terrain = TerrainPreset::Continents;
  bool erosion = true, airfields = true, trees = true;  // trees: what the plane can hit
  FlightPreset flight = FlightPreset::Aero;
  bool assist = true;
  double timeOfDay = 15.5;  // hours: for the viewer (the flight does not depend on it)
};

// The axes on the recording's grid and the lever on it (or -1): what the step flies.
FlightInput quantized(const FlightInput& in);

// One change, at a step counted from the recording's start.
struct RecordedEvent {
  enum class Kind : std::uint8_t { Input, Start, Park, Respawn, Model, State };
  Kind kind = Kind::Input;
  std::int64_t step = 0;
  FlightInput input;           // Input: the controls from this step on
  glm::dvec3 position{0.0};    // Start: where; Park: the wheels' point
  double heading = 0.0;        // Start, Park: radians
  bool clearOfTerrain = false;  // Start: lifted clear of the terrain there
  FlightPreset flight = FlightPreset::Aero;  // Model
  bool assist = true;                        // Model
  FlightState state;        // State: the flight as it was (a recording begun in mid-flight)
  double flightTime = 0.0;  // State: the flight model's clock
};

struct Recording {
  RecordedWorld world;
  std::vector<RecordedEvent> events;  // by step
  std::int64_t steps = 0;            // steps recorded in all
};

// The file's bytes; what parseRecording reads back (the same recording).
std::vector<std::uint8_t> encodeRecording(const Recording& recording);
struct RecordingParse {
  Recording recording;
  std::string error;  // "" when it was read; otherwise what is wrong, for a person
  bool ok() const { return error.empty(); }
};
RecordingParse parseRecording(const std::uint8_t* bytes, std::size_t size);

// A hash of the flight state's bits (FNV-1a over its fields): equal hashes, equal flights.
std::uint64_t stateHash(const FlightState& s);
std::string hexHash(std::uint64_t hash);  // 16 lower-case hex digits

// Writes a recording as it happens, in the file's form (a long flight costs its bytes, a few a
// change, not a struct a step).
class Recorder {
 public:
  void begin(const RecordedWorld& world);  // a new recording; the last is gone
  bool begun() const { return begun_; }
  const RecordedWorld& world() const { return world_; }
  void add(const RecordedEvent& e);  // at e.step, no earlier than the last
  // The step's controls: a change is recorded when they differ from the last step's.
  void input(std::int64_t step, const FlightInput& in);
  // The file, ended after `steps` steps.
  std::vector<std::uint8_t> file(std::int64_t steps) const;
  std::size_t size() const { return body_.size(); }  // bytes so far

 private:
  RecordedWorld world_;
  std::vector<std::uint8_t> body_;  // the changes
  FlightInput input_;              // the controls of the last step
  std::int64_t last_ = 0;          // the step of the last change
  bool begun_ = false;
};

// Plays a recording's steps back: before each step the changes due at it, in order.
class RecordingPlayer {
 public:
  explicit RecordingPlayer(Recording recording) : recording_(std::move(recording)) {}
  const Recording& recording() const { return recording_; }
  std::int64_t step() const { return step_; }  // the next step to play
  bool done() const { return step_ >= recording_.steps; }
  template <typename Apply>
  void applyDue(Apply apply) {
    while (next_ < recording_.events.size() && recording_.events[next_].step <= step_) apply(recording_.events[next_++]);
  }
  void stepped() { ++step_; }

 private:
  Recording recording_;
  std::size_t next_ = 0;
  std::int64_t step_ = 0;
};

}  // namespace sky
