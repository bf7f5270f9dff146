#include "core/audio/flight_sound.h"

#include <algorithm>
#include <cmath>

#include "core/math/units.h"

namespace sky {

namespace {

constexpr double kRate = sound::kSampleRate;
constexpr int kBlock = 32;  // samples between the filters' coefficient updates

// The one-pole coefficient that closes 63 % of a gap in `seconds`.
double rampRate(double seconds) { return 1.0 - std::exp(-1.0 / (seconds * kRate)); }
double lowPassRate(double hz) { return 1.0 - std::exp(-2.0 * kPi * hz / kRate); }

// The engine's speed as a fraction of full power: idle at 30 %, the propeller windmilling
// with airspeed, boost over-revving it.
double rpmFraction(double throttle, bool boost, double airspeed) {
  const double powered = 0.3 + 0.7 * std::clamp(throttle, 0.0, 1.0);
  const double windmill = 0.5 * std::min(1.0, std::max(0.0, airspeed) / 120.0);
  return std::max(powered, windmill) * (boost ? 1.15 : 1.0);
}

double hzAtRpm(double rpm) { return 30.0 + 80.0 * rpm; }

// Each part's loudness (amplitudes before the volume).
constexpr double kEngineIdle = 0.10, kEngineFull = 0.30;  // + kEngineFull x rpm^1.5
constexpr double kBoostGain = 1.2;
constexpr double kWindAt70 = 1.1;       // the wind's band-passed noise at 70 m/s
constexpr double kWhistleFrom = 60.0;   // m/s
constexpr double kHorn = 0.14;
constexpr double kThump = 0.9;
constexpr double kWindDamping = 1.4;  // the wind's band-pass: Q about 0.7

}  // namespace

double sound::engineHz(double throttle, bool boost, double airspeed) {
  return hzAtRpm(rpmFraction(throttle, boost, airspeed));
}

FlightSound::FlightSound(std::uint64_t seed) : rng_(seed * 0x9E3779B97F4A7C15ull + 1) {
  rpm_.rate = rampRate(0.6);          // the engine spools up and down
  engineGain_.rate = rampRate(0.3);
  boost_.rate = rampRate(0.15);
  wind_.rate = rampRate(0.25);
  horn_.rate = rampRate(0.006);       // quick, without a click
  cockpit_.rate = rampRate(0.12);     // the view's change
  master_.rate = rampRate(0.02);
  nearA_ = lowPassRate(5000.0);       // the engine heard through the air, from behind
  muffledA_ = lowPassRate(450.0);     // and through the cockpit's walls
}

float FlightSound::noise() {  // xorshift64*: the same samples from the same seed, on every target
  rng_ ^= rng_ >> 12;
  rng_ ^= rng_ << 25;
  rng_ ^= rng_ >> 27;
  const std::uint64_t r = rng_ * 0x2545F4914F6CDD1Dull;
  return static_cast<float>(static_cast<double>(r >> 40) / static_cast<double>(1ull << 23) - 1.0);
}

void FlightSound::set(const SoundInput& in) {
  const bool running = !in.crashed;
  rpm_.target = running ? rpmFraction(in.throttle, in.boost, in.airspeed) : 0.0;
  engineGain_.target = running ? kEngineIdle + kEngineFull * std::pow(rpm_.target, 1.5) : 0.0;
  boost_.target = in.boost && running ? 1.0 : 0.0;
  wind_.target = std::max(0.0, in.airspeed);
  horn_.target = in.stallWarning && running ? 1.0 : 0.0;
  cockpit_.target = in.cockpit ? 1.0 : 0.0;
  const double volume = std::clamp(in.volume, 0.0, 1.0);
  master_.target = in.silent ? 0.0 : volume * volume;
  if (in.crashed && !wasCrashed_ && started_) thump_ = 1.0;
  wasCrashed_ = in.crashed;
  if (!started_) {  // the first state is where the sound starts, not a ramp from silence
    started_ = true;
    for (Smoothed* s : {&rpm_, &engineGain_, &boost_, &wind_, &horn_, &cockpit_, &master_}) s->value = s->target;
  }
}

void FlightSound::updateBlock() {
  // The wind's band rises with airspeed; the whistle wavers slowly (0.4 Hz).
  const double centre = std::min(5000.0, 200.0 + 20.0 * wind_.value);
  svfF_ = 2.0 * std::sin(kPi * centre / kRate);
  wobblePhase_ += 2.0 * kPi * 0.4 * kBlock / kRate;
  if (wobblePhase_ >= 2.0 * kPi) wobblePhase_ -= 2.0 * kPi;
  wobble_ = 1.0 + 0.02 * std::sin(wobblePhase_);
}

void FlightSound::render(float* stereo, int frames) {
  const double thumpDecay = std::exp(-1.0 / (0.3 * kRate));
  const double rumbleA = lowPassRate(30.0), jitterA = lowPassRate(4.0), thumpA = lowPassRate(180.0);
  for (int i = 0; i < frames; ++i) {
    if (blockLeft_-- <= 0) {
      updateBlock();
      blockLeft_ = kBlock - 1;
    }
    for (Smoothed* s : {&rpm_, &engineGain_, &boost_, &wind_, &horn_, &cockpit_, &master_}) s->step();

    // The engine: the propeller's note and its harmonics, rough with slow noise.
    rumble_ += rumbleA * (noise() - rumble_);
    jitter_ += jitterA * (noise() - jitter_);
    const double f0 = hzAtRpm(rpm_.value) * (1.0 + 0.15 * jitter_);
    enginePhase_ += 2.0 * kPi * f0 / kRate;
    if (enginePhase_ >= 2.0 * kPi) enginePhase_ -= 2.0 * kPi;
    const double s1 = std::sin(enginePhase_), twoCos = 2.0 * std::cos(enginePhase_);
    double prev = 0.0, cur = s1, tone = 0.0;
    for (int k = 1; k <= 8; ++k) {  // sin(k x) by the recurrence, one sine and one cosine a sample
      const double weight = (k == 2 ? 0.8 : 1.0 / k) * (1.0 + 0.15 * boost_.value * (k - 1));
      tone += weight * cur;
      const double next = twoCos * cur - prev;
      prev = cur;
      cur = next;
    }
    const double engine = 0.5 * tone * engineGain_.value * (1.0 + (kBoostGain - 1.0) * boost_.value) * (1.0 + 6.0 * rumble_);
    nearLow_ += nearA_ * (engine - nearLow_);
    muffledLow_ += muffledA_ * (engine - muffledLow_);
    const double heard = (1.0 - cockpit_.value) * nearLow_ + cockpit_.value * 1.3 * muffledLow_;

    // The wind: noise band-passed around a centre that rises with airspeed, louder as its square,
    // a little different in each ear; above 60 m/s a whistle.
    const double v = wind_.value;
    const double windGain = kWindAt70 * std::min(1.6, (v / 70.0) * (v / 70.0)) * (1.0 + 0.6 * cockpit_.value);
    auto svf = [this](Svf& s, double in) {
      s.low += svfF_ * s.band;
      const double high = in - s.low - kWindDamping * s.band;
      s.band += svfF_ * high;
      return 0.7 * s.band + 0.3 * s.low;
    };
    const double windL = windGain * svf(windL_, noise()), windR = windGain * svf(windR_, noise());
    whistlePhase_ += 2.0 * kPi * (600.0 + 9.0 * v) * wobble_ / kRate;
    if (whistlePhase_ >= 2.0 * kPi) whistlePhase_ -= 2.0 * kPi;
    const double whistle = 0.05 * std::clamp((v - kWhistleFrom) / 40.0, 0.0, 1.0) * std::sin(whistlePhase_);

    // The stall horn: a reedy note, odd harmonics (sin 3x and sin 5x as polynomials of sin x).
    double horn = 0.0;
    if (horn_.value > 1e-5) {
      hornPhase_ += 2.0 * kPi * sound::kHornHz / kRate;
      if (hornPhase_ >= 2.0 * kPi) hornPhase_ -= 2.0 * kPi;
      const double s = std::sin(hornPhase_), s2 = s * s;
      const double s3 = s * (3.0 - 4.0 * s2), s5 = s * (5.0 - 20.0 * s2 + 16.0 * s2 * s2);
      horn = kHorn * horn_.value * (s + 0.3 * s3 + 0.15 * s5);
    }

    // A crash's thump: a falling low note and a burst of low noise, dying away.
    double thump = 0.0;
    if (thump_ > 1e-4) {
      thumpPhase_ += 2.0 * kPi * (35.0 + 45.0 * thump_) / kRate;
      thumpLow_ += thumpA * (noise() - thumpLow_);
      thump = kThump * thump_ * (0.7 * std::sin(thumpPhase_) + 4.0 * thumpLow_);
      thump_ *= thumpDecay;
    }

    const double centre = heard + whistle + horn + thump;
    const double gain = master_.value;
    auto limit = [](double x) {  // soft above 0.8, never past 1
      const double a = std::fabs(x);
      if (a <= 0.8) return x;
      return std::copysign(0.8 + 0.2 * std::tanh((a - 0.8) / 0.2), x);
    };
    stereo[2 * i] = static_cast<float>(limit(gain * (centre + windL)));
    stereo[2 * i + 1] = static_cast<float>(limit(gain * (centre + windR)));
  }
}

}  // namespace sky
