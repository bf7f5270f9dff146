// The flight's sound, made here from the flight's state (no recorded samples): a propeller
// engine, the wind over the airframe, the stall warning horn and a crash's thump, mixed for
// the view (the chase camera hears the plane from behind, the cockpit hears the engine muffled
// through the airframe and more of the wind). No device here: it fills buffers that the
// platform layer plays, or that OpenAL's loopback renders into a WAV file. Every change of
// state is ramped sample by sample, so nothing clicks or steps as the throttle moves.
#pragma once

#include <cstdint>

namespace sky {

// What the sound follows, set once a frame (or a simulation step).
struct SoundInput {
  double throttle = 0.0;  // the lever, 0..1
  double airspeed = 0.0;  // m/s
  bool boost = false;
  bool stallWarning = false;  // the horn sounds while it is on
  bool crashed = false;       // a thump as it turns on; the engine stops
  bool cockpit = false;       // the view: cockpit (true) or chase
  bool silent = false;        // paused or hidden: fades out
  double volume = 1.0;        // 0..1 (0 also when muted); the loudness goes as its square
};

namespace sound {
inline constexpr int kSampleRate = 48000;  // Hz, on both targets
inline constexpr int kChannels = 2;        // interleaved left, right
inline constexpr double kHornHz = 1100.0;  // the stall horn's note
// The propeller's note (its fundamental, Hz) once the engine has spooled to this state.
double engineHz(double throttle, bool boost, double airspeed);
}  // namespace sound

class FlightSound {
 public:
  explicit FlightSound(std::uint64_t seed = 1);

  void set(const SoundInput& input);  // what the next samples ramp toward
  // Writes `frames` stereo frames (2 x frames floats, each within [-1, 1]).
  void render(float* stereo, int frames);

 private:
  struct Smoothed {  // a one-pole ramp toward a target
    double value = 0.0, target = 0.0, rate = 0.0;
    void step() { value += rate * (target - value); }
  };
  float noise();  // white, in [-1, 1)
  void updateBlock();  // the filters' coefficients, every few samples

  bool started_ = false, wasCrashed_ = false;
  std::uint64_t rng_;
  Smoothed rpm_, engineGain_, boost_, wind_, horn_, cockpit_, master_;
  double enginePhase_ = 0.0, hornPhase_ = 0.0, whistlePhase_ = 0.0, thumpPhase_ = 0.0;
  double wobblePhase_ = 0.0, wobble_ = 1.0;  // the whistle's slow waver
  double thump_ = 0.0;  // the thump's envelope, 1 at the crash
  double rumble_ = 0.0, jitter_ = 0.0;  // slow noises: the engine's roughness
  double nearLow_ = 0.0, muffledLow_ = 0.0;  // the engine through the air / through the airframe
  double thumpLow_ = 0.0;
  struct Svf {  // a state-variable band-pass, one per ear
    double low = 0.0, band = 0.0;
  } windL_, windR_;
  double svfF_ = 0.0, nearA_ = 0.0, muffledA_ = 0.0;
  int blockLeft_ = 0;
};

}  // namespace sky
