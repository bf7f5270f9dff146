// The app's sound: the flight's synthesis (core/audio) heard through the speakers, or, with
// --audio-out, mixed by OpenAL's loopback device in step with the simulation and written as a
// WAV when the run ends. No device is no error: one warning, and the flight goes on silent.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/audio/flight_sound.h"
#include "core/config/settings.h"
#include "core/report/frame_report.h"
#include "core/sim/simulation.h"
#include "platform/audio_output.h"
#include "platform/platform.h"

namespace sky {

class AppSound {
 public:
  // Opens what `settings` ask for: the loopback for --audio-out now; otherwise the speakers,
  // except in automation runs (--frames) without --volume, at the second frame heard: their
  // start (the page's AudioContext: about 0.1 - 0.2 s) stays out of the first frame's way.
  void open(Host& host, const Settings& settings);

  // M: mutes or unmutes, and says which.
  const char* toggleMute() {
    muted_ = !muted_;
    return muted_ ? "Sound off (M)" : "Sound on (M)";
  }
  bool muted() const { return muted_; }
  // "playing", "muted", "recording" (--audio-out), "starting" (the first frame: the speakers
  // open at the second) or "off" (no device, or none wanted).
  const char* state() const;
  long long framesMade() const { return made_; }
  void report(FrameReport& r, int volume) const;  // what it does, at what volume, how much it made

  // Once a frame, after the simulation: the flight as it is now (`silent`: paused or hidden).
  // The loopback makes the samples up to the simulation's clock; the speakers, enough to stay a
  // little ahead of what they play.
  void hear(const Simulation& sim, bool silent, int volume);
  // --audio-out: writes the WAV (once). False when it could not be written (the host was told why).
  bool finish(Host& host);

 private:
  void make(int frames, const SoundInput& heard);
  void update(const SoundInput& heard, double simSeconds, int volume);

  FlightSound synth_;
  std::unique_ptr<AudioOutput> out_;
  std::string wavPath_;
  bool muted_ = false, warned_ = false, written_ = false;
  bool speakersWanted_ = false;  // and not open yet
  long long framesHeard_ = 0;
  long long made_ = 0;  // frames made since the start
  std::vector<float> mix_;
  std::vector<std::int16_t> pcm_;
  Host* host_ = nullptr;
};

}  // namespace sky
