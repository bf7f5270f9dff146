#include "app/sound.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/audio/wav.h"
#include "core/io/file_write.h"

namespace sky {

namespace {
constexpr double kAhead = 0.12;  // seconds the speakers' queue stays ahead: a frame of 100 ms never starves it
}  // namespace

void AppSound::open(Host& host, const Settings& settings) {
  host_ = &host;
  std::string error;
  if (!settings.audioOutPath.empty()) {
    wavPath_ = settings.audioOutPath;
    out_ = AudioOutput::openLoopback(error);
    if (!out_) host.warn("no sound in " + wavPath_ + ": " + error);
    return;
  }
  speakersWanted_ = settings.frames == 0 || settings.volumeGiven;  // automation: silent unless asked
}

const char* AppSound::state() const {
  if (speakersWanted_) return "starting";  // until the second frame
  if (!out_) return "off";
  if (out_->loopback()) return "recording";
  return muted_ ? "muted" : "playing";
}

void AppSound::report(FrameReport& r, int volume) const {
  r.audio = state();
  r.volume = volume;
  r.audioSeconds = static_cast<double>(made_) / sound::kSampleRate;
}

void AppSound::make(int frames, const SoundInput& heard) {
  synth_.set(heard);
  mix_.resize(static_cast<std::size_t>(frames) * 2);
  synth_.render(mix_.data(), frames);
  pcm_.resize(mix_.size());
  for (std::size_t i = 0; i < mix_.size(); ++i) pcm_[i] = pcm16(mix_[i]);
  out_->queue(pcm_);
  made_ += frames;
}

void AppSound::hear(const Simulation& sim, bool silent, int volume) {
  if (speakersWanted_ && ++framesHeard_ >= 2) {
    speakersWanted_ = false;
    std::string error;
    out_ = AudioOutput::openSpeakers(error);
    if (!out_) host_->warn("no sound: " + error);
  }
  if (!out_) return;
  const FlightState& s = sim.flight().state();
  SoundInput heard;
  heard.throttle = s.throttle;
  heard.airspeed = glm::length(sim.flight().velocity());
  heard.boost = s.boost;
  heard.stallWarning = sim.flight().params().model == FlightPreset::Aero && s.stallWarning && !s.crashed;
  heard.crashed = s.crashed;
  heard.cockpit = sim.chase().viewMode() == ViewMode::Cockpit;
  heard.silent = silent;
  update(heard, sim.time(), volume);
}

void AppSound::update(const SoundInput& heard, double simSeconds, int volume) {
  if (!out_) return;
  SoundInput in = heard;
  in.volume = muted_ ? 0.0 : volume / 100.0;
  if (out_->loopback()) {
    const long long due = std::llround(simSeconds * sound::kSampleRate);
    if (due > made_) make(static_cast<int>(due - made_), in);
  } else {
    const int wanted = out_->framesWanted(kAhead);
    if (wanted > 0) make(wanted, in);
  }
  if (!out_->problem().empty() && !warned_) {
    warned_ = true;
    host_->warn("sound: " + out_->problem());
  }
}

bool AppSound::finish(Host& host) {
  if (wavPath_.empty() || written_) return true;
  written_ = true;
  std::vector<std::int16_t> none;
  if (out_) out_->flush();
  const std::vector<std::int16_t>& samples = out_ ? out_->rendered() : none;
  std::string error;
  if (writeFile(wavPath_, wavFile(samples, sound::kChannels, sound::kSampleRate), error)) return true;
  host.fatal("cannot write --audio-out: " + error);
  return false;
}

}  // namespace sky
