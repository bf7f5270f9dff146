#include "app/replays.h"

#include <cstdio>

#include "core/io/file_read.h"
#include "core/io/file_write.h"

namespace sky {

namespace {

std::string minutesAndSeconds(double seconds) {
  char text[32];
  const long long s = static_cast<long long>(seconds);
  std::snprintf(text, sizeof text, "%lld:%02lld", s / 60, s % 60);
  return text;
}

}  // namespace

bool readRecording(const std::string& path, Recording& out, std::string& error) {
  constexpr std::size_t kMaxBytes = std::size_t{64} << 20;  // days of flying; /dev/zero is no recording
  std::string bytes;
  if (!readFile(path, "flight recording", kMaxBytes, bytes, error)) return false;
  RecordingParse parsed = parseRecording(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  if (!parsed.ok()) return error = path + ": " + parsed.error, false;
  out = std::move(parsed.recording);
  return true;
}

bool parseLinkedRecording(const std::vector<std::uint8_t>& bytes, Recording& out, std::string& error) {
  RecordingParse parsed = parseRecording(bytes.data(), bytes.size());
  if (!parsed.ok()) return error = "the link's flight: " + parsed.error, false;
  out = std::move(parsed.recording);
  return true;
}

void settingsForReplay(const RecordedWorld& world, Settings& s) {
  s.seed = world.seed;
  s.terrain = world.terrain;
  s.erosion = world.erosion;
  s.airfields = world.airfields;
  // What the plane can hit stands, and is seen (auto draws none in classic).
  if (world.trees && (s.trees == TreeQuality::Off || (s.trees == TreeQuality::Auto && world.terrain == TerrainPreset::Classic))) {
    s.trees = TreeQuality::Low;
  }
  if (!world.trees) s.trees = TreeQuality::Off;
  s.flight = world.flight;
  s.assist = world.assist;
  s.timeOfDay = world.timeOfDay;
  s.startPosition.reset();
}

std::string startReplay(Simulation& sim, Recording r) {
  const std::string told = "Replaying " + minutesAndSeconds(static_cast<double>(r.steps) / kStepsPerSecond) + " of flight (seed " +
                           std::to_string(r.world.seed) + ", " + terrainPresetName(r.world.terrain) + ")";
  sim.replay(std::move(r));
  return told;
}

bool writeRecording(const Simulation& sim, const std::string& path, Host& host) {
  const std::vector<std::uint8_t> bytes = sim.recordingFile();
  std::string error;
  if (writeFile(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), error)) return true;
  host.fatal("cannot write the flight recording: " + error);
  return false;
}

std::string keepFlight(const Simulation& sim, Host& host, bool share) {
  if (share) {
    host.shareFlight(sim.recordingFile());
    return {};
  }
  std::string error;
  const std::string where = host.saveFlight(sim.recordingFile(), error);
  return where.empty() ? "Flight not saved: " + error : "Flight saved: " + where;
}

void reportReplay(FrameReport& r, const Simulation& sim) {
  r.stateHash = hexHash(stateHash(sim.flight().state()));
  r.recordedSteps = sim.recordedSteps();
  r.replayEnded = sim.replayEnded();
  if (const RecordingPlayer* p = sim.replaying()) {
    r.replayStep = p->step();
    r.replaySteps = p->recording().steps;
  }
}

}  // namespace sky
