// Recorded flights (core/sim/replay.h): a flight recorded by the simulation replays from its file
// to the same state bits at every second, through dives, stalls, crashes, respawns, a change of
// flight model and a landing; the file reads back as it was written and names what is wrong with
// a damaged one; and a golden flight of ten simulated minutes ends in the same state bits
// natively and in WebAssembly (this suite runs on both), so a flight recorded on one target
// replays on the other.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/math/fnv.h"
#include "core/math/portable.h"
#include "core/sim/replay.h"
#include "core/sim/simulation.h"
#include "core/sim/world_ties.h"
#include "core/terrain/airfields.h"
#include "core/terrain/terrain.h"

namespace sky {
namespace {

constexpr double kFrame = 1.0 / 60.0;

ScriptEvent axis(double time, ScriptAxis a, double value) {
  ScriptEvent e;
  e.time = time;
  e.kind = ScriptEvent::Axis;
  e.axis = a;
  e.value = value;
  return e;
}

ScriptEvent key(double time, Key k, bool down) {
  ScriptEvent e;
  e.time = time;
  e.kind = down ? ScriptEvent::Press : ScriptEvent::Release;
  e.key = k;
  return e;
}

// A flight that does what a replay must get right, `cycles` times 60 s: full power and a climb,
// a stall (the lever closed, the stick back), a dive into the ground (a crash, then the respawn
// after its delay), turns with rudder and roll, a respawn asked for (R) and the boost.
std::vector<ScriptEvent> testFlight(int cycles) {
  std::vector<ScriptEvent> s;
  for (int c = 0; c < cycles; ++c) {
    const double t = 60.0 * c;
    s.push_back(axis(t + 0.0, ScriptAxis::Throttle, 1.0));
    s.push_back(axis(t + 0.0, ScriptAxis::Pitch, 0.35));
    s.push_back(axis(t + 6.0, ScriptAxis::Throttle, -1.0));
    s.push_back(axis(t + 6.0, ScriptAxis::Pitch, 1.0));  // the stall
    s.push_back(axis(t + 14.0, ScriptAxis::Pitch, -1.0));
    s.push_back(axis(t + 14.0, ScriptAxis::Throttle, 1.0));  // the dive, to the ground
    s.push_back(axis(t + 30.0, ScriptAxis::Pitch, 0.2));
    s.push_back(axis(t + 30.0, ScriptAxis::Roll, -0.7));
    s.push_back(axis(t + 33.0, ScriptAxis::Roll, 0.0));
    s.push_back(axis(t + 33.0, ScriptAxis::Yaw, 0.4));
    s.push_back(key(t + 36.0, Key::Shift, true));
    s.push_back(key(t + 40.0, Key::Shift, false));
    s.push_back(axis(t + 40.0, ScriptAxis::Yaw, 0.0));
    s.push_back(key(t + 45.0, Key::R, true));  // a respawn asked for
    s.push_back(key(t + 45.1, Key::R, false));
    s.push_back(axis(t + 50.0, ScriptAxis::Pitch, -0.3));
    s.push_back(axis(t + 52.0, ScriptAxis::Pitch, 0.0));
  }
  return s;
}

std::shared_ptr<const Terrain> world(TerrainPreset preset) {
  TerrainParams p;
  p.preset = preset;
  p.erosion = preset == TerrainPreset::Continents;
  p.airfields = true;
  p.trees = true;
  return std::make_shared<const Terrain>(1, p);
}

// Flies `sim` for `seconds` of 60 Hz frames with a mouse nudge now and then (as a person's), and
// returns the state's hash at every second; `crashes` counts the crashes on the way.
std::vector<std::uint64_t> fly(Simulation& sim, int seconds, bool mouse, int* crashes = nullptr) {
  std::vector<std::uint64_t> hashes;
  bool crashed = sim.flight().crashed();
  for (int second = 0; second < seconds; ++second) {
    for (int frame = 0; frame < 60; ++frame) {
      if (mouse && frame % 7 == 0) sim.addMouse({3.0 * ((second + frame) % 5 - 2), 2.0}, 0.002, false);
      sim.advance(kFrame, false, {});
      if (crashes && sim.flight().crashed() && !crashed) ++*crashes;
      crashed = sim.flight().crashed();
    }
    hashes.push_back(stateHash(sim.flight().state()));
  }
  return hashes;
}

TEST(Replay, ARecordedFlightReplaysFromItsFileToTheSameStateEverySecond) {
  const std::shared_ptr<const Terrain> terrain = world(TerrainPreset::Continents);
  Simulation live;
  live.setFlightModel(FlightPreset::Aero, true);
  connectWorld(live, terrain, true, 12.0);
  live.start({-3000.0, 400.0, 3000.0}, 3.5, true);
  live.playScript(testFlight(2));
  int crashes = 0;
  std::vector<std::uint64_t> recorded = fly(live, 70, true, &crashes);
  EXPECT_GE(crashes, 1) << "the flight must crash and respawn on the way";
  // A change of model and a parked start on Lindunis's runway, then a take-off roll.
  live.setFlightModel(FlightPreset::Classic, true);
  std::vector<std::uint64_t> more = fly(live, 10, false);
  recorded.insert(recorded.end(), more.begin(), more.end());
  live.setFlightModel(FlightPreset::Aero, true);
  std::vector<Airfield> fields;
  terrain->airfieldsNear(-8000, -8000, 8000, 8000, fields);
  ASSERT_FALSE(fields.empty());
  const RunwayStart lined = lineUp(fields.front());
  live.park(lined.wheels, lined.headingRadians);
  live.playScript(std::vector<ScriptEvent>{axis(0.0, ScriptAxis::Throttle, 1.0), axis(9.0, ScriptAxis::Pitch, 0.4)});
  more = fly(live, 20, false);
  recorded.insert(recorded.end(), more.begin(), more.end());
  const std::vector<std::uint8_t> file = live.recordingFile();
  std::printf("recorded %zu s (%lld steps): %zu bytes\n", recorded.size(), static_cast<long long>(live.recordedSteps()), file.size());

  const RecordingParse parsed = parseRecording(file.data(), file.size());
  ASSERT_TRUE(parsed.ok()) << parsed.error;
  EXPECT_EQ(parsed.recording.steps, 100 * kStepsPerSecond);
  EXPECT_EQ(parsed.recording.world.seed, 1u);
  EXPECT_EQ(parsed.recording.world.timeOfDay, 12.0);

  // The replay: another simulation, the same world, the file's flight; frames of another length.
  Simulation replayed;
  connectWorld(replayed, world(TerrainPreset::Continents), parsed.recording.world.trees, parsed.recording.world.timeOfDay);
  replayed.replay(parsed.recording);
  ASSERT_NE(replayed.replaying(), nullptr);
  for (std::size_t second = 0; second < recorded.size(); ++second) {
    for (int step = 0; step < kStepsPerSecond; step += 3) replayed.advance(3.0 / kStepsPerSecond, false, {});
    ASSERT_EQ(hexHash(stateHash(replayed.flight().state())), hexHash(recorded[second])) << "diverged in second " << second + 1;
  }
  EXPECT_EQ(replayed.replaying(), nullptr) << "the replay ends with the recording";
  // Recorded again as it was replayed: the same file.
  EXPECT_EQ(replayed.recordingFile(), file);
}

TEST(Replay, TheFileReadsBackAsItWasWritten) {
  Recording rec;
  rec.world.seed = 77;
  rec.world.terrain = TerrainPreset::Classic;
  rec.world.erosion = false;
  rec.world.flight = FlightPreset::Classic;
  rec.world.timeOfDay = 6.25;
  RecordedEvent start;
  start.kind = RecordedEvent::Kind::Start;
  start.position = {1.5, 200.0, -3.25};
  start.heading = 0.75;
  start.clearOfTerrain = true;
  rec.events.push_back(start);
  RecordedEvent in;
  in.step = 10;
  in.input = quantized(FlightInput{0.5, -0.25, 1.0, 0.3, true, 0.8, true});
  rec.events.push_back(in);
  RecordedEvent model;
  model.kind = RecordedEvent::Kind::Model;
  model.step = 500;
  model.flight = FlightPreset::Aero;
  model.assist = false;
  rec.events.push_back(model);
  rec.steps = 1000;
  const std::vector<std::uint8_t> bytes = encodeRecording(rec);
  const RecordingParse back = parseRecording(bytes.data(), bytes.size());
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.recording.world.seed, 77u);
  EXPECT_EQ(back.recording.world.terrain, TerrainPreset::Classic);
  EXPECT_FALSE(back.recording.world.erosion);
  EXPECT_EQ(back.recording.world.timeOfDay, 6.25);
  ASSERT_EQ(back.recording.events.size(), 3u);
  EXPECT_EQ(back.recording.events[0].position, start.position);
  EXPECT_EQ(back.recording.events[0].heading, 0.75);
  EXPECT_TRUE(back.recording.events[0].clearOfTerrain);
  EXPECT_EQ(back.recording.events[1].step, 10);
  EXPECT_EQ(back.recording.events[1].input.roll, in.input.roll);
  EXPECT_EQ(back.recording.events[1].input.lever, in.input.lever);
  EXPECT_TRUE(back.recording.events[1].input.brakes);
  EXPECT_EQ(back.recording.events[2].flight, FlightPreset::Aero);
  EXPECT_FALSE(back.recording.events[2].assist);
  EXPECT_EQ(back.recording.steps, 1000);
  EXPECT_EQ(encodeRecording(back.recording), bytes);
}

TEST(Replay, ADamagedFileIsNamedForWhatIsWrongWithIt) {
  Recording rec;
  RecordedEvent start;
  start.kind = RecordedEvent::Kind::Start;
  start.position = {0.0, 300.0, 0.0};
  rec.events.push_back(start);
  rec.steps = 240;
  const std::vector<std::uint8_t> good = encodeRecording(rec);
  const auto error = [](std::vector<std::uint8_t> b) { return parseRecording(b.data(), b.size()).error; };
  EXPECT_EQ(error(good), "");
  EXPECT_NE(error({'P', 'N', 'G', 1, 2, 3}).find("not a Skyscape flight recording"), std::string::npos);
  std::vector<std::uint8_t> newer = good;
  newer[4] = kRecordingFormat + 1;
  EXPECT_NE(error(newer).find("newer Skyscape"), std::string::npos) << error(newer);
  std::vector<std::uint8_t> cut(good.begin(), good.end() - 5);
  EXPECT_NE(error(cut).find("damaged or cut short"), std::string::npos) << error(cut);
  std::vector<std::uint8_t> edited = good;
  edited[20] ^= 0x10;
  EXPECT_NE(error(edited).find("damaged or cut short"), std::string::npos) << error(edited);
  EXPECT_NE(error({}).find("not a Skyscape"), std::string::npos);
}

TEST(Replay, TheStepsControlsAreOnTheRecordingsGrid) {
  const FlightInput q = quantized(FlightInput{0.30001, -2.0, std::nan(""), 1.0 / 3.0, false, 0.123456, false});
  EXPECT_EQ(q.throttle * 4096.0, std::round(q.throttle * 4096.0));
  EXPECT_NEAR(q.throttle, 0.30001, 1.0 / 8192.0);
  EXPECT_EQ(q.yaw, -1.0);   // clamped
  EXPECT_EQ(q.pitch, 0.0);  // not a number: none
  EXPECT_NEAR(q.roll, 1.0 / 3.0, 1.0 / 8192.0);
  EXPECT_EQ(quantized(FlightInput{}).lever, -1.0);  // the lever left alone stays so
  EXPECT_EQ(quantized(q).roll, q.roll);
}

// Ten minutes of simulated flight over the default world (continents, eroded, its trees and
// airfields), with crashes,
// respawns, stalls and a mouse, hashed at every second: the same hash natively and in
// WebAssembly. The golden value was taken natively; a change to the flight model changes it (and
// the recording format's version with it, docs/replays.md).
TEST(Replay, GoldenFlightIsIdenticalOnEveryTarget) {
  Simulation sim;
  sim.setFlightModel(FlightPreset::Aero, true);
  connectWorld(sim, world(TerrainPreset::Continents), true, 15.5);
  sim.start({-3000.0, 300.0, 3000.0}, 0.5, true);
  sim.playScript(testFlight(10));
  std::uint64_t h = kFnvStart;
  int crashes = 0;
  for (const std::uint64_t second : fly(sim, 600, true, &crashes)) h = fnv(h, &second, sizeof second);
  const std::vector<std::uint8_t> file = sim.recordingFile();
  std::printf("golden flight: 600 s, %d crashes, %zu bytes recorded, hash %s\n", crashes, file.size(), hexHash(h).c_str());
  EXPECT_GE(crashes, 5);
  EXPECT_EQ(hexHash(h), "fb7581b39d12c22d");
}

}  // namespace
}  // namespace sky
