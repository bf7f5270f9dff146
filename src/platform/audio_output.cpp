#include "platform/audio_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <AL/al.h>
#include <AL/alc.h>
#ifndef __EMSCRIPTEN__
#include <AL/alext.h>
#endif

#include "core/audio/flight_sound.h"

namespace sky {

namespace {

constexpr int kPool = 16;  // buffers: up to 340 ms queued

ALCdevice* dev(void* p) { return static_cast<ALCdevice*>(p); }
ALCcontext* ctx(void* p) { return static_cast<ALCcontext*>(p); }

std::string alError(const char* what) {
  const ALenum e = alGetError();
  if (e == AL_NO_ERROR) return "";
  return std::string(what) + " failed (OpenAL error 0x" + [e] {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%04x", static_cast<unsigned>(e));
    return std::string(hex);
  }() + ")";
}

#if defined(ALC_SOFT_loopback)
// The loopback's mix comes back as floats (no dither, which would stir silence into noise);
// OpenAL read the 16-bit samples as s / 32768, so this is their exact inverse.
std::int16_t fromMix(float f) {
  return static_cast<std::int16_t>(std::clamp<long>(std::lround(f * 32768.0f), -32768, 32767));
}
#endif

}  // namespace

std::unique_ptr<AudioOutput> AudioOutput::openSpeakers(std::string& error) {
#ifndef __EMSCRIPTEN__
  // OpenAL Soft's own log would say again, in its words, what the one warning says.
  setenv("ALSOFT_LOGLEVEL", "0", 0);
#endif
  std::unique_ptr<AudioOutput> out(new AudioOutput);
  ALCdevice* device = alcOpenDevice(nullptr);
  if (!device) {
#ifdef __EMSCRIPTEN__
    error = "this browser has no Web Audio";
#else
    error = "no audio device could be opened";
#endif
    return nullptr;
  }
  out->device_ = device;
#ifdef __EMSCRIPTEN__
  const ALCint* attributes = nullptr;  // the browser's own rate; Web Audio resamples
#else
  const ALCint attributes[] = {ALC_FREQUENCY, sound::kSampleRate, 0};
#endif
  out->context_ = alcCreateContext(device, attributes);
  if (!out->context_) {
    error = "the audio device gave no context";
    return nullptr;
  }
  if (!out->start(error)) return nullptr;
  return out;
}

std::unique_ptr<AudioOutput> AudioOutput::openLoopback(std::string& error) {
#if defined(ALC_SOFT_loopback)
  if (!alcIsExtensionPresent(nullptr, "ALC_SOFT_loopback")) {
    error = "this OpenAL has no loopback device (ALC_SOFT_loopback)";
    return nullptr;
  }
  const auto open = reinterpret_cast<LPALCLOOPBACKOPENDEVICESOFT>(alcGetProcAddress(nullptr, "alcLoopbackOpenDeviceSOFT"));
  std::unique_ptr<AudioOutput> out(new AudioOutput);
  out->loopback_ = true;
  ALCdevice* device = open ? open(nullptr) : nullptr;
  if (!device) {
    error = "OpenAL's loopback device could not be opened";
    return nullptr;
  }
  out->device_ = device;
  out->render_ = reinterpret_cast<void*>(alcGetProcAddress(device, "alcRenderSamplesSOFT"));
  std::vector<ALCint> attributes = {ALC_FORMAT_CHANNELS_SOFT, ALC_STEREO_SOFT, ALC_FORMAT_TYPE_SOFT, ALC_FLOAT_SOFT,
                                    ALC_FREQUENCY, sound::kSampleRate};
#ifdef ALC_HRTF_SOFT
  attributes.insert(attributes.end(), {ALC_HRTF_SOFT, ALC_FALSE});
#endif
#ifdef ALC_OUTPUT_LIMITER_SOFT
  attributes.insert(attributes.end(), {ALC_OUTPUT_LIMITER_SOFT, ALC_FALSE});  // the mix is limited already
#endif
  attributes.push_back(0);
  out->context_ = alcCreateContext(device, attributes.data());
  if (!out->context_ || !out->render_) {
    error = "OpenAL's loopback device cannot mix 48 kHz stereo floats";
    return nullptr;
  }
  if (!out->start(error)) return nullptr;
  return out;
#else
  error = "this build renders no sound offline";
  return nullptr;
#endif
}

bool AudioOutput::start(std::string& error) {
  alcMakeContextCurrent(ctx(context_));
  alGetError();
  alGenSources(1, &source_);
  std::vector<ALuint> buffers(kPool);
  alGenBuffers(kPool, buffers.data());
  free_.assign(buffers.begin(), buffers.end());
  alSourcei(source_, AL_SOURCE_RELATIVE, AL_TRUE);  // with the listener: no panning, no distance
  alSource3f(source_, AL_POSITION, 0.0f, 0.0f, 0.0f);
#ifdef AL_DIRECT_CHANNELS_SOFT
  // Stereo straight to the two speakers (OpenAL Soft would otherwise place it as two sources).
  if (alIsExtensionPresent("AL_SOFT_direct_channels")) alSourcei(source_, AL_DIRECT_CHANNELS_SOFT, AL_TRUE);
#endif
  error = alError("setting up the sound's source");
  return error.empty();
}

AudioOutput::~AudioOutput() {
  if (context_) {
    alcMakeContextCurrent(ctx(context_));
    if (source_) {
      alSourceStop(source_);
      ALint queued = 0;
      alGetSourcei(source_, AL_BUFFERS_QUEUED, &queued);
      std::vector<ALuint> done(static_cast<std::size_t>(queued));
      if (queued > 0) alSourceUnqueueBuffers(source_, queued, done.data());
      free_.insert(free_.end(), done.begin(), done.end());
      alDeleteSources(1, &source_);
    }
    if (!free_.empty()) alDeleteBuffers(static_cast<ALsizei>(free_.size()), free_.data());
    alcMakeContextCurrent(nullptr);
    alcDestroyContext(ctx(context_));
  }
  if (device_) alcCloseDevice(dev(device_));
}

void AudioOutput::reclaim() {
  ALint processed = 0;
  alGetSourcei(source_, AL_BUFFERS_PROCESSED, &processed);
  if (processed <= 0) return;
  std::vector<ALuint> done(static_cast<std::size_t>(processed));
  alSourceUnqueueBuffers(source_, processed, done.data());
  free_.insert(free_.end(), done.begin(), done.end());
  queued_ -= processed;
}

int AudioOutput::framesWanted(double ahead) {
  reclaim();
  const int target = std::min(kPool, static_cast<int>(std::ceil(ahead * sound::kSampleRate / kBufferFrames)));
  return std::max(0, target - queued_) * kBufferFrames;
}

void AudioOutput::queue(const std::vector<std::int16_t>& samples) {
  const int frames = static_cast<int>(samples.size() / 2);
  if (frames == 0) return;
  if (!loopback_) {
    for (int at = 0; at < frames && !free_.empty(); at += kBufferFrames) {
      const int n = std::min(kBufferFrames, frames - at);
      const ALuint buffer = free_.back();
      free_.pop_back();
      alBufferData(buffer, AL_FORMAT_STEREO16, samples.data() + 2 * at, n * 4, sound::kSampleRate);
      alSourceQueueBuffers(source_, 1, &buffer);
      ++queued_;
    }
    ALint state = 0;
    alGetSourcei(source_, AL_SOURCE_STATE, &state);
    if (state != AL_PLAYING) alSourcePlay(source_);  // the first time, or after the queue ran dry
    if (problem_.empty()) problem_ = alError("playing the sound");
    return;
  }
#if defined(ALC_SOFT_loopback)
  if (free_.empty()) {  // many short frames in flight
    ALuint more = 0;
    alGenBuffers(1, &more);
    free_.push_back(more);
  }
  const ALuint buffer = free_.back();
  free_.pop_back();
  alBufferData(buffer, AL_FORMAT_STEREO16, samples.data(), frames * 4, sound::kSampleRate);
  alSourceQueueBuffers(source_, 1, &buffer);
  ++queued_;
  ALint state = 0;
  alGetSourcei(source_, AL_SOURCE_STATE, &state);
  if (state != AL_PLAYING) alSourcePlay(source_);  // once, at the start
  unmixed_ += frames;
  // The mix stays a buffer behind the queue, so the source never runs dry and restarts between
  // two frames (flush() mixes the rest): what comes out is what went in, frame for frame.
  mix(unmixed_ - kBufferFrames);
#endif
}

void AudioOutput::flush() {
  if (loopback_) mix(unmixed_);
}

void AudioOutput::mix(int frames) {
#if defined(ALC_SOFT_loopback)
  if (frames <= 0) return;
  mixed_.resize(static_cast<std::size_t>(frames) * 2);
  reinterpret_cast<LPALCRENDERSAMPLESSOFT>(render_)(dev(device_), mixed_.data(), frames);
  for (const float f : mixed_) rendered_.push_back(fromMix(f));
  unmixed_ -= frames;
  reclaim();
  if (problem_.empty()) problem_ = alError("mixing the sound");
#else
  (void)frames;
#endif
}

}  // namespace sky
