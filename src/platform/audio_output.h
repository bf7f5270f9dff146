// The sound's way out, through OpenAL on both targets: OpenAL Soft natively, Emscripten's
// OpenAL over Web Audio in the page. The samples are made and mixed in core/audio; this only
// opens a device and keeps one source's queue of buffers filled. Natively it can also open
// OpenAL Soft's loopback device instead, which mixes into memory as fast as it is asked, with
// no sound card: the way --audio-out renders a flight's sound in step with the simulation.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sky {

class AudioOutput {
 public:
  // 16-bit stereo at core/audio's rate (sound::kSampleRate), interleaved.
  static constexpr int kBufferFrames = 1024;  // a queued buffer: about 21 ms

  // The speakers. Null, with `error` set, where there are none (no device, no Web Audio).
  static std::unique_ptr<AudioOutput> openSpeakers(std::string& error);
  // OpenAL Soft's loopback device (the desktop's only; null, with `error` set, in the page or
  // where the extension is missing).
  static std::unique_ptr<AudioOutput> openLoopback(std::string& error);
  ~AudioOutput();
  AudioOutput(const AudioOutput&) = delete;
  AudioOutput& operator=(const AudioOutput&) = delete;

  bool loopback() const { return loopback_; }
  // Speakers: how many frames to queue now to keep `ahead` seconds in front of what is heard
  // (a whole number of buffers). Buffers already played are taken back first.
  int framesWanted(double ahead);
  // Queues `frames` frames (a multiple of kBufferFrames on the speakers; any count on the
  // loopback, which mixes them at once into rendered()).
  void queue(const std::vector<std::int16_t>& samples);
  // Loopback: mixes what is still queued (the mix runs a buffer behind the queue).
  void flush();
  // Loopback: what OpenAL mixed, as 16-bit stereo, since the start.
  const std::vector<std::int16_t>& rendered() const { return rendered_; }
  // A message when something went wrong after opening ("" while all is well).
  const std::string& problem() const { return problem_; }

 private:
  AudioOutput() = default;
  bool start(std::string& error);
  void mix(int frames);  // loopback
  void reclaim();        // takes back the buffers played

  void* device_ = nullptr;   // ALCdevice
  void* context_ = nullptr;  // ALCcontext
  unsigned source_ = 0;
  std::vector<unsigned> free_;  // buffers not in the queue
  int queued_ = 0;
  bool loopback_ = false;
  [[maybe_unused]] void* render_ = nullptr;  // alcRenderSamplesSOFT (the loopback only)
  int unmixed_ = 0;  // loopback: frames queued and not yet mixed
  std::vector<float> mixed_;
  std::vector<std::int16_t> rendered_;
  std::string problem_;
};

}  // namespace sky
